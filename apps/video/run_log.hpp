#pragma once
/// @file
/// log.csv read back by column name (for `stylet video` and `stylet track`'s tests): the true and the
/// measured tip, the reference, the error, the tensions, the stage and the sensor's status per step.

#include <filesystem>
#include <vector>

#include "common/run_data_error.hpp"
#include "simulation/logged_step.hpp"

namespace stylet {

/// Throws RunDataError naming the file, line and column of what is missing or malformed.
std::vector<LoggedStep> readRunLog(const std::filesystem::path& file);

}  // namespace stylet
