#include "simulation/multibody/chain_kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "controller/cross_matrix.hpp"

namespace stylet {

Eigen::Matrix<double, 3, 6> pointVelocityMap(const Eigen::Vector3d& point) {
  Eigen::Matrix<double, 3, 6> map;
  map << -crossMatrix(point), Eigen::Matrix3d::Identity();
  return map;
}

Eigen::Matrix<double, 3, 6> directionRateMap(const Eigen::Vector3d& direction) {
  Eigen::Matrix<double, 3, 6> map;
  map << -crossMatrix(direction), Eigen::Matrix3d::Zero();
  return map;
}

ChainKinematics::ChainKinematics(std::vector<double> link_lengths_mm)
    : link_length_mm_(std::move(link_lengths_mm)) {
  if (link_length_mm_.empty()) throw std::invalid_argument("the chain needs at least one link");
  double start = 0.0;
  for (const double length : link_length_mm_) {
    if (!(length > 0.0)) throw std::invalid_argument("link lengths must be > 0 mm");
    link_start_mm_.push_back(start);
    start += length;
  }
  rotation_.assign(link_length_mm_.size(), Eigen::Matrix3d::Identity());
  origin_.assign(link_length_mm_.size(), Eigen::Vector3d::Zero());
  twist_.resize(6, angleCount());
  setConfiguration(0.0, Eigen::VectorXd::Zero(angleCount()));
}

void ChainKinematics::setConfiguration(double base_z_mm, const Eigen::VectorXd& q) {
  if (q.size() != angleCount()) throw std::invalid_argument("joint angle vector has the wrong size");
  Eigen::Matrix3d parent = Eigen::Matrix3d::Identity();
  Eigen::Vector3d joint(0.0, 0.0, base_z_mm);
  for (int i = 0; i < linkCount(); ++i) {
    if (i > 0) joint = origin_[i - 1] + rotation_[i - 1].col(2) * link_length_mm_[i - 1];
    // Body-fixed X, then Y, then Z: each axis is the previous frame's, after the earlier rotations.
    const Eigen::Matrix3d after_x = parent * Eigen::AngleAxisd(q(3 * i), Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Matrix3d after_y =
        after_x * Eigen::AngleAxisd(q(3 * i + 1), Eigen::Vector3d::UnitY()).matrix();
    rotation_[i] = after_y * Eigen::AngleAxisd(q(3 * i + 2), Eigen::Vector3d::UnitZ()).matrix();
    origin_[i] = joint;
    const Eigen::Vector3d axes[3] = {parent.col(0), after_x.col(1), after_y.col(2)};
    for (int k = 0; k < 3; ++k) twist_.col(3 * i + k) << axes[k], joint.cross(axes[k]);
    parent = rotation_[i];
  }
}

void ChainKinematics::pointJacobian(int link, const Eigen::Vector3d& point_world,
                                    Eigen::MatrixXd& jacobian) const {
  jacobian.setZero(3, angleCount());
  jacobian.leftCols(3 * (link + 1)) = pointVelocityMap(point_world) * twist_.leftCols(3 * (link + 1));
}

}  // namespace stylet
