#pragma once
/// @file
/// One step of a run as log.csv records it and a video or a comparison reads it back: the true and the
/// measured tip, the reference, the error, the tensions, the stage and the statuses.

#include <Eigen/Core>
#include <string>

namespace stylet {

struct LoggedStep {
  int step = 0;
  double time_s = 0.0;
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero(), measured_mm = Eigen::Vector3d::Zero(),
                  reference_mm = Eigen::Vector3d::Zero(), tensions_N = Eigen::Vector3d::Zero();
  double error_mm = 0.0, stage_mm = 0.0;
  std::string status, sensor_status;
};

}  // namespace stylet
