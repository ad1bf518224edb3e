#pragma once
/// @file
/// `stylet run`: runs scenarios headless (closed loop or open loop), one run folder each, and prints a table
/// row per run against the paper's figures where the scenario quotes them.

#include <string>
#include <vector>

namespace stylet {

struct RunOptions {
  std::vector<std::string> scenario_files;
  std::vector<std::string> overrides;  ///< "key.path=value", applied to every scenario
  std::string out_dir = "results";
};

/// Returns the exit code (0 every run finished, 1 a run stopped or failed, 2 bad input, 130/143
/// interrupted).
int runRunCommand(const RunOptions& options);

}  // namespace stylet
