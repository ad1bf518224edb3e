#pragma once
/// @file
/// How the point forces on the chain change with its configuration, gathered while the forces are computed:
/// a force at a point on one link may depend on the position of a point, or on a direction, carried by a
/// link (itself or another). Assembled into dQ/dq = sum J_force^T (dF/dx) J_x with the chain's twists in
/// O(links^2) (a composite sum from the tip for same-link terms, a block for each pair of links).
/// Units: N, mm, rad.

#include <Eigen/Core>
#include <vector>

#include "simulation/multibody/chain_kinematics.hpp"

namespace stylet {

class ChainForceDerivatives {
 public:
  explicit ChainForceDerivatives(int link_count = 0) { resize(link_count); }
  void resize(int link_count);
  void clear();
  /// The force at world point force_point on force_link changes by derivative [N/mm] times the motion of
  /// world point point on link. Links < 0 are the prescribed base (no term).
  void addPositionDependence(int force_link, const Eigen::Vector3d& force_point, int link,
                             const Eigen::Vector3d& point, const Eigen::Matrix3d& derivative);
  /// The force changes by derivative [N] times the rate of the unit direction carried by link.
  void addDirectionDependence(int force_link, const Eigen::Vector3d& force_point, int link,
                              const Eigen::Vector3d& direction, const Eigen::Matrix3d& derivative);
  /// stiffness += dQ/dq (angleCount square) from these dependences and, if given, the loads' stiffness at
  /// constant forces by joint (ChainLoads::jointLoadStiffness).
  void addTo(const ChainKinematics& chain, Eigen::MatrixXd& stiffness,
             const std::vector<Eigen::Matrix3d>* joint_load_stiffness = nullptr) const;

  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  /// The terms in twist form, for a recursive solver (ChainTangentSolver): a term applies to angle pairs
  /// (j, m) as t_j^T M t_m. Same-link terms hold every term's part where both angles are at or before its
  /// nearer link; a pair keeps the rest.
  struct LinkPair {
    int force_link, link;
    Matrix6d term;
  };
  const Matrix6d& sameLinkTerm(int link) const { return same_link_[link]; }
  const std::vector<LinkPair>& pairs() const { return pairs_; }
  int linkCount() const { return link_count_; }

 private:
  void addTerm(int force_link, int link, const Matrix6d& term);
  int link_count_ = 0;
  std::vector<Matrix6d> same_link_;  ///< terms with both links equal, by link
  std::vector<LinkPair> pairs_;      ///< the rest, one per pair of links
  std::vector<int> pair_slot_;       ///< link_count^2 lookup into pairs_, -1 when unused
  // Workspace of addTo.
  mutable Eigen::Matrix<double, 6, Eigen::Dynamic> upper_, lower_, upper_before_joint_, lower_before_joint_;
  mutable Eigen::Matrix<double, Eigen::Dynamic, 6> twists_by_row_, lower_by_row_, lower_before_joint_by_row_;
};

}  // namespace stylet
