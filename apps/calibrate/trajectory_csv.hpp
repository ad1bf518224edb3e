#pragma once
/// @file
/// Measured calibration paths (bench recordings) as CSV: rows tendon,tension_N,x_mm,y_mm,z_mm with tendon
/// 1-3, one path per (tendon, tension) in the order they first appear.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace stylet {

struct CalibrationPath {
  int tendon = 0;  ///< 0-2 (printed 1-3)
  double tension_N = 0.0;
  std::vector<Eigen::Vector3d> points_mm;
};

/// Throws std::runtime_error naming the file and line of the first bad row.
std::vector<CalibrationPath> readPathsCsv(const std::string& file);

}  // namespace stylet
