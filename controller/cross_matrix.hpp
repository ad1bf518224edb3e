#pragma once
/// @file
/// The cross-product matrix: crossMatrix(v) * w = v x w.

#include <Eigen/Core>

namespace stylet {

inline Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace stylet
