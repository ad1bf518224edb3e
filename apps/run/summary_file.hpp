#pragma once
/// @file
/// Reading a run folder's summary.json, for the commands that compare or tabulate finished runs.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>

namespace stylet {

/// The parsed RUN/summary.json. Throws CommandInputError naming the file when it is missing or not JSON.
nlohmann::json readRunSummary(const std::filesystem::path& run);

}  // namespace stylet
