#pragma once
/// @file
/// The convergence part of `stylet study report`: for a study with refined factors (varied one at a time
/// from their first level), each refined factor's sequence of the convergence metrics' vector — the run with
/// every refined factor at its first level, then the runs where this factor alone is refined — analysed by
/// estimateConvergence, per context (scenario and the values of the other factors). Writes
/// DIR/convergence.csv and returns the text to print.

#include <filesystem>
#include <string>

#include "apps/study/runs_table.hpp"
#include "apps/study/study_folder.hpp"

namespace stylet {

/// Empty when the study has no refinement. Throws OutputError when the file cannot be written.
std::string writeConvergenceReport(const std::filesystem::path& csv_file, const RunsTable& table,
                                   const StudyRecord& record);

}  // namespace stylet
