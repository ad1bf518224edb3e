#pragma once
/// @file
/// The stylet's kinematic chain in Simbody: a base on a prescribed slider along z (the insertion stage) and
/// links joined by spherical (Gimbal) joints; link frames, station Jacobians and generalized forces, all in
/// mm and N. The reference the closed-form ChainKinematics is tested against (chain_kinematics_test.cpp).
/// With dynamic_stylet.cpp the only unit that includes Simbody, so the rest of the build stays fast.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "simulation/multibody/multibody_parameters.hpp"

namespace stylet {

/// Point forces gathered per link, reduced to a force and a moment about the link's origin.
struct LinkWrenches {
  std::vector<Eigen::Vector3d> moment_N_mm, force_N;
  void resize(int links);
  void clear();
};

class StyletChain {
 public:
  explicit StyletChain(const StyletGeometry& geometry);
  ~StyletChain();
  StyletChain(const StyletChain&) = delete;
  StyletChain& operator=(const StyletChain&) = delete;

  int linkCount() const { return link_count_; }
  /// Three Gimbal angles per joint (body-fixed X-Y-Z); joint i sits at the proximal end of link i.
  int angleCount() const { return 3 * link_count_; }
  double linkLengthMm(int link) const { return link_length_mm_[link]; }
  /// Distance of link's proximal joint from the base along the straight stylet.
  double linkStartMm(int link) const { return link_start_mm_[link]; }

  /// Poses the chain: the base at (0, 0, base_z_mm) looking along +z, joint angles q [rad].
  void setConfiguration(double base_z_mm, const Eigen::VectorXd& joint_angles_rad);
  const Eigen::Matrix3d& linkRotation(int link) const { return rotation_[link]; }
  const Eigen::Vector3d& linkOrigin(int link) const { return origin_[link]; }
  Eigen::Vector3d stationPosition(int link, const Eigen::Vector3d& station_in_link) const {
    return origin_[link] + rotation_[link] * station_in_link;
  }

  /// Rows 3k..3k+2 are d(position of station k)/dq, k indexing (links, stations_in_link).
  void stationJacobians(const std::vector<int>& links, const std::vector<Eigen::Vector3d>& stations_in_link,
                        Eigen::MatrixXd& jacobian) const;
  /// J^T F: the generalized forces [N mm] on the joint angles of the given link wrenches.
  void generalizedForces(const LinkWrenches& wrenches, Eigen::VectorXd& forces) const;

 private:
  struct Simbody;
  std::unique_ptr<Simbody> simbody_;
  int link_count_ = 0;
  std::vector<double> link_length_mm_, link_start_mm_;
  std::vector<Eigen::Matrix3d> rotation_;
  std::vector<Eigen::Vector3d> origin_;
};

}  // namespace stylet
