#pragma once
/// @file
/// `stylet calibrate`: the paper's Sec. II-C on any plant (or on measured paths from a CSV). Planar
/// insertions at several tensions on each tendon, a circle fit per path, kappa = c tau per tendon, and a
/// calibration file (stylet-calibration/1) that the controller plugin and the geometric plant load.

#include <string>
#include <vector>

namespace stylet {

struct CalibrateOptions {
  std::string scenario_file;
  std::string trajectories_csv;  ///< empty: run the scenario's plant
  std::string out_dir;
  std::vector<std::string> overrides;
  bool allow_hardware = false;  ///< --allow-hardware: a person means to move a non-simulated plant
};

/// Returns the process exit code (0 ok, 1 the plant failed, 2 bad input); reports go to stdout/stderr.
int runCalibrateCommand(const CalibrateOptions& options);

}  // namespace stylet
