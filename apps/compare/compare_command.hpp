#pragma once
/// @file
/// `stylet compare`: the paper's Sec. V-B model validation. One open-loop profile (insertion speed and three
/// tensions over time) drives both the scenario's plant and the geometric model (with compare.mapping, e.g. a
/// calibration file; exact zero-order-hold steps, started from the plant's initial tip state); the tip
/// distance between them is reported against insertion depth (stage travel), in mm and in % of the inserted
/// length, with overlay and error plots (as the paper's Fig. 6).

#include <string>
#include <vector>

namespace stylet {

struct CompareOptions {
  std::vector<std::string> scenario_files;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool allow_hardware = false;  ///< --allow-hardware: a person means to move a non-simulated plant
};

/// Returns the exit code (0 ok, 1 a plant failed, 2 bad input).
int runCompareCommand(const CompareOptions& options);

}  // namespace stylet
