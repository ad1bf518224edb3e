#include "simulation/multibody/chain_force_derivatives.hpp"

#include <algorithm>

#include "controller/cross_matrix.hpp"

namespace stylet {

void ChainForceDerivatives::resize(int link_count) {
  link_count_ = link_count;
  same_link_.assign(link_count, Matrix6d::Zero());
  pairs_.clear();
  pair_slot_.assign(static_cast<std::size_t>(link_count) * link_count, -1);
}

void ChainForceDerivatives::clear() {
  for (auto& term : same_link_) term.setZero();
  for (const LinkPair& pair : pairs_)
    pair_slot_[static_cast<std::size_t>(pair.force_link) * link_count_ + pair.link] = -1;
  pairs_.clear();
}

// With X_p = [-[p]x, I] (pointVelocityMap) the term is X_a^T D X_b, written out by blocks.
void ChainForceDerivatives::addPositionDependence(int force_link, const Eigen::Vector3d& force_point,
                                                  int link, const Eigen::Vector3d& point,
                                                  const Eigen::Matrix3d& derivative) {
  if (force_link < 0 || link < 0) return;
  const Eigen::Matrix3d lever_times_derivative = crossMatrix(force_point) * derivative;
  const Eigen::Matrix3d point_cross = crossMatrix(point);
  Matrix6d term;
  term << -lever_times_derivative * point_cross, lever_times_derivative, -derivative * point_cross,
      derivative;
  addTerm(force_link, link, term);
}

// With the direction's rate map [-[u]x, 0] (directionRateMap) the term is X_a^T D [-[u]x, 0].
void ChainForceDerivatives::addDirectionDependence(int force_link, const Eigen::Vector3d& force_point,
                                                   int link, const Eigen::Vector3d& direction,
                                                   const Eigen::Matrix3d& derivative) {
  if (force_link < 0 || link < 0) return;
  const Eigen::Matrix3d rate = -derivative * crossMatrix(direction);
  Matrix6d term = Matrix6d::Zero();
  term.topLeftCorner<3, 3>() = crossMatrix(force_point) * rate;
  term.bottomLeftCorner<3, 3>() = rate;
  addTerm(force_link, link, term);
}

void ChainForceDerivatives::addTerm(int force_link, int link, const Matrix6d& term) {
  // A term applies to angle pairs (j, m) with j moving the force's link and m the other: j at or before
  // force_link's joint, m at or before link's. The part where both are at or before the nearer joint is a
  // same-link term there; a pair of different links keeps the rest.
  same_link_[std::min(force_link, link)] += term;
  if (force_link == link) return;
  int& slot = pair_slot_[static_cast<std::size_t>(force_link) * link_count_ + link];
  if (slot < 0) {
    slot = static_cast<int>(pairs_.size());
    pairs_.push_back({force_link, link, Matrix6d::Zero()});
  }
  pairs_[slot].term += term;
}

void ChainForceDerivatives::addTo(const ChainKinematics& chain, Eigen::MatrixXd& stiffness,
                                  const std::vector<Eigen::Matrix3d>* joint_load_stiffness) const {
  // Same-link terms: entry (j, m) is t_j^T C t_m with C the composite of the terms at or after the later
  // joint of the two, so column m of the upper part is T^T (C_m t_m) and row j of the lower part
  // (C_j^T t_j)^T T. The load stiffness a_j^T S_m a_m (j at or before m, mirrored) joins the same products:
  // S_m a_m in the upper, S_j a_j in the lower.
  const auto& twists = chain.twists();
  const Eigen::Index angles = chain.angleCount();
  upper_.resize(6, angles);
  lower_.resize(6, angles);
  Matrix6d composite = Matrix6d::Zero();
  for (int link = link_count_ - 1; link >= 0; --link) {
    composite += same_link_[link];
    const Eigen::Matrix<double, 6, 3> own = twists.middleCols<3>(3 * link);
    upper_.middleCols<3>(3 * link).noalias() = composite * own;
    lower_.middleCols<3>(3 * link).noalias() = composite.transpose() * own;
    if (joint_load_stiffness) {
      const Eigen::Matrix3d& s = (*joint_load_stiffness)[link];
      upper_.middleCols<3>(3 * link).topRows<3>().noalias() += s * own.topRows<3>();
      lower_.middleCols<3>(3 * link).topRows<3>().noalias() += s * own.topRows<3>();
    }
  }
  // Pairs of neighbouring links act like same-link terms limited to the earlier joints: a force on link a
  // depending on link a + 1 adds t_j^T M t_m for j up to a and m on a + 1 (an addition to column m's upper
  // product, above its own joint's rows); the reverse adds to row j's lower product, left of its joint.
  upper_before_joint_ = upper_;
  lower_before_joint_ = lower_;
  for (const LinkPair& pair : pairs_) {
    const int near = std::min(pair.force_link, pair.link), far = std::max(pair.force_link, pair.link);
    if (far == near + 1) {
      const Eigen::Matrix<double, 6, 3> own = twists.middleCols<3>(3 * far);
      if (pair.force_link < pair.link)
        upper_before_joint_.middleCols<3>(3 * far).noalias() += pair.term * own;
      else
        lower_before_joint_.middleCols<3>(3 * far).noalias() += pair.term.transpose() * own;
      continue;
    }
    const auto up_to_near = twists.leftCols(3 * (near + 1));
    const auto between = twists.middleCols(3 * (near + 1), 3 * (far - near));
    if (pair.force_link < pair.link) {  // j up to the force's link, m beyond it up to the other
      stiffness.block(0, 3 * (near + 1), 3 * (near + 1), 3 * (far - near)).noalias() +=
          up_to_near.transpose() * (pair.term * between);
    } else {
      stiffness.block(3 * (near + 1), 0, 3 * (far - near), 3 * (near + 1)).noalias() +=
          (between.transpose() * pair.term) * up_to_near;
    }
  }
  // Column by column (an inner dimension of 6 is too thin for a matrix product to pay off).
  twists_by_row_ = twists.transpose();
  lower_by_row_ = lower_.transpose();
  lower_before_joint_by_row_ = lower_before_joint_.transpose();
  for (Eigen::Index m = 0; m < angles; ++m) {
    const Eigen::Index joint_start = m - m % 3, next_joint = joint_start + 3;
    stiffness.col(m).head(joint_start).noalias() +=
        twists_by_row_.topRows(joint_start) * upper_before_joint_.col(m);
    stiffness.col(m).segment(joint_start, m + 1 - joint_start).noalias() +=
        twists_by_row_.middleRows(joint_start, m + 1 - joint_start) * upper_.col(m);
    stiffness.col(m).segment(m + 1, next_joint - m - 1).noalias() +=
        lower_by_row_.middleRows(m + 1, next_joint - m - 1) * twists.col(m);
    stiffness.col(m).tail(angles - next_joint).noalias() +=
        lower_before_joint_by_row_.bottomRows(angles - next_joint) * twists.col(m);
  }
}

}  // namespace stylet
