#pragma once
/// @file
/// log.csv read back by column name (for `stylet video` and `stylet track`'s tests): the true and the
/// measured tip, the reference, the error, the tensions, the stage and the sensor's status per step.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace stylet {

struct LoggedStep {
  int step = 0;
  double time_s = 0.0;
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero(), measured_mm = Eigen::Vector3d::Zero(),
                  reference_mm = Eigen::Vector3d::Zero(), tensions_N = Eigen::Vector3d::Zero();
  double error_mm = 0.0, stage_mm = 0.0;
  std::string status, sensor_status;
};

/// Throws RunDataError (shape_frames.hpp) naming the file, line and column of what is missing or malformed.
std::vector<LoggedStep> readRunLog(const std::filesystem::path& file);

}  // namespace stylet
