#pragma once
/// @file
/// Point forces on the chain's links, and what they do to the joint angles: the generalized forces
/// Q = J^T F, and the load stiffness dQ/dq at constant forces (the forces' geometric stiffness,
/// F . d2p/dq dq) in a form of one 3 x 3 matrix per joint, both by one pass from the tip. Units: N, mm, rad.

#include <Eigen/Core>
#include <vector>

#include "simulation/multibody/chain_kinematics.hpp"

namespace stylet {

class ChainLoads {
 public:
  explicit ChainLoads(int link_count = 0) { resize(link_count); }
  void resize(int link_count);
  void clear();
  /// A force [N] at world point p [mm] on link (link < 0: the base, which takes it as a reaction).
  void add(int link, const Eigen::Vector3d& point_mm, const Eigen::Vector3d& force_N);

  /// Q [N mm] for the chain's configuration.
  void generalizedForces(const ChainKinematics& chain, Eigen::VectorXd& forces) const;
  /// The load stiffness at constant forces, by joint: for angles j at or before m (m at joint i),
  /// dQ_j/dq_m = a_j^T S_i a_m with S_i = G_i - tr(G_i) I, G_i = sum over the points distal to joint i of
  /// (p - o_i) F^T (symmetric as a whole; ChainForceDerivatives::addTo assembles it) [N mm].
  void jointLoadStiffness(const ChainKinematics& chain, std::vector<Eigen::Matrix3d>& per_joint) const;

 private:
  std::vector<Eigen::Vector3d> force_N_;       ///< sum of the forces on each link
  std::vector<Eigen::Matrix3d> first_moment_;  ///< sum of p F^T on each link [N mm]
};

}  // namespace stylet
