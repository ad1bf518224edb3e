#pragma once
/// @file
/// Forward kinematics of the stylet's chain in closed form: a base on the insertion stage at (0, 0, base_z)
/// looking along +z, and links joined by spherical joints, each three body-fixed X-Y-Z angles (Simbody's
/// Gimbal, which tests cross-check it against). Every joint angle is a rotation about a world axis through
/// its joint, so its twist (axis; joint x axis) gives every Jacobian: d(point)/dq_j = a_j x (p - o_j).
/// Units: mm, rad.

#include <Eigen/Core>
#include <vector>

namespace stylet {

using Twist = Eigen::Matrix<double, 6, 1>;  ///< (angular; linear at the world origin)

class ChainKinematics {
 public:
  /// Link lengths from the base to the tip [mm]; joint i sits at the proximal end of link i.
  explicit ChainKinematics(std::vector<double> link_lengths_mm);

  int linkCount() const { return static_cast<int>(link_length_mm_.size()); }
  int angleCount() const { return 3 * linkCount(); }
  double linkLengthMm(int link) const { return link_length_mm_[link]; }
  /// Distance of link's proximal joint from the base along the straight chain.
  double linkStartMm(int link) const { return link_start_mm_[link]; }

  /// Poses the chain for joint angles q [rad] (3 per joint).
  void setConfiguration(double base_z_mm, const Eigen::VectorXd& joint_angles_rad);
  const Eigen::Matrix3d& linkRotation(int link) const { return rotation_[link]; }
  const Eigen::Vector3d& linkOrigin(int link) const { return origin_[link]; }
  Eigen::Vector3d stationPosition(int link, const Eigen::Vector3d& station_in_link) const {
    return origin_[link] + rotation_[link] * station_in_link;
  }
  /// Column j: the twist of joint angle j in the world (unit axis; position of the joint x axis).
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& twists() const { return twist_; }
  Eigen::Vector3d axis(int angle) const { return twist_.col(angle).head<3>(); }

  /// d(world point p on link)/dq: 3 x angleCount, zero beyond the link's own joint.
  void pointJacobian(int link, const Eigen::Vector3d& point_world, Eigen::MatrixXd& jacobian) const;

 private:
  std::vector<double> link_length_mm_, link_start_mm_;
  std::vector<Eigen::Matrix3d> rotation_;
  std::vector<Eigen::Vector3d> origin_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> twist_;
};

/// The 3 x 6 map from a twist to the velocity of world point p: v + w x p.
Eigen::Matrix<double, 3, 6> pointVelocityMap(const Eigen::Vector3d& point);
/// The 3 x 6 map from a twist to the rate of a world direction u carried by the body: w x u.
Eigen::Matrix<double, 3, 6> directionRateMap(const Eigen::Vector3d& direction);

}  // namespace stylet
