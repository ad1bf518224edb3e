#pragma once
/// @file
/// The paired part of `stylet study report` (a study's `paired: FACTOR`): the runs at the factor's two
/// levels that are alike in everything else (scenario, sample, replicate, every other factor) are pairs; per
/// metric, over all pairs and per level of each other factor: the pairs, each side's mean and maximum, and at
/// how many pairs the first level's value is the larger (a sign test: common random numbers make the
/// difference the factor's). Writes DIR/paired.csv and returns the text to print.

#include <filesystem>
#include <string>

#include "apps/study/runs_table.hpp"
#include "apps/study/study_folder.hpp"

namespace stylet {

/// Empty when the study has no paired factor. Throws OutputError when the file cannot be written.
std::string writePairedReport(const std::filesystem::path& csv_file, const RunsTable& table,
                              const StudyRecord& record);

}  // namespace stylet
