#pragma once
/// @file
/// `stylet sweep`: one scenario over a grid of key values (every combination of the --vary lists), a run
/// folder each, a table row per run in sweep.csv as the sweep goes, and per-value means in sweep_summary.csv.

#include <string>
#include <vector>

namespace stylet {

struct SweepOptions {
  std::string scenario_file;
  std::vector<std::string> variations;  ///< "key=[v1, v2, ...]", see SweepGrid
  std::vector<std::string> overrides;   ///< "key=value", applied to every run
  bool allow_hardware = false;          ///< --allow-hardware: a person means to move a non-simulated plant
  /// --confirm-start-state: on a plant that cannot reset itself, ask a person (one line of standard input)
  /// before each run; without it such a sweep of more than one run is refused.
  bool confirm_start_state = false;
  std::string out_dir;
  bool force = false;  ///< run more than kMaxSweepCombinations combinations
};

/// Returns the exit code (0 every run finished, 1 a run stopped early or failed, 2 bad input, 130/143
/// interrupted).
int runSweepCommand(const SweepOptions& options);

}  // namespace stylet
