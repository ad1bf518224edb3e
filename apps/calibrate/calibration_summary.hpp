#pragma once
/// @file
/// summary.json of a calibration's folder, as a run's: state, the scenario, and per calibrated tendon the fit
/// (c, R^2, how far kappa = c tau holds) and the shape of its top level's path (the constant-curvature
/// circle's residual and the curvature of each half, apps/study/tip_path_metrics.hpp), so that a study of
/// calibrations tabulates them like any run's metrics: `tendon_1.curvature_per_tension_per_mm_N`.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/study/tip_path_metrics.hpp"

namespace stylet {

struct CalibratedTendonSummary {
  int tendon = 1;  ///< 1 to 3
  double curvature_per_tension_per_mm_N = 0.0, r_squared = 0.0;
  double linear_up_to_N = 0.0;   ///< the highest level within the linearity tolerance
  bool nonlinear_found = false;  ///< a level beyond it left the tolerance
  double top_level_N = 0.0;      ///< the highest tension calibrated
  TipPathMetrics top_level_path;
};

struct CalibrationSummary {
  std::string scenario, source_file;  ///< the scenario's name and file
  std::string source;                 ///< the plant's file, or the trajectories' file
  std::vector<CalibratedTendonSummary> tendons;
};

/// Writes DIR/summary.json whole (state finished). Throws OutputError.
void writeCalibrationSummary(const std::filesystem::path& dir, const CalibrationSummary& summary);

}  // namespace stylet
