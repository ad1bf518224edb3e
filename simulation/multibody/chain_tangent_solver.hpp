#pragma once
/// @file
/// Solves the chain's tangent system (diag(K) - dQ/dq) x = b in O(links), without forming the matrix.
///
/// In twist form dQ/dq x is a recursion along the chain, like the inverse dynamics of a serial robot: the
/// cumulative twist v_i = sum of t_j x_j up to joint i goes out from the base, a "force" f_i = the sum of the
/// terms' M v over the links at and after i comes back from the tip, and joint i's rows are t_i^T f_i (plus
/// the loads' stiffness, which has the same shape). Eliminating the joints from the tip, each joint's angles
/// become an affine function of its parent's twist, exactly as in the articulated-body algorithm; the
/// backward sweep factors 3 x 3 blocks, the forward sweep recovers the angles. This is block Gaussian
/// elimination without pivoting between joints: factor() refuses (and the caller falls back to a dense LU)
/// when a joint's block is near singular or a term couples links that are not neighbours.
/// Units: whatever the terms carry (N mm / rad for the stylet).

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "simulation/multibody/chain_force_derivatives.hpp"
#include "simulation/multibody/chain_kinematics.hpp"

namespace stylet {

class ChainTangentSolver {
 public:
  /// joint_stiffness: diag(K), 3 per joint; joint_load_stiffness: ChainLoads::jointLoadStiffness.
  bool factor(const ChainKinematics& chain, const ChainForceDerivatives& derivatives,
              const std::vector<Eigen::Matrix3d>& joint_load_stiffness,
              const Eigen::VectorXd& joint_stiffness);
  /// x with (diag(K) - dQ/dq) x = rhs; only after a successful factor().
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;
  /// (diag(K) - dQ/dq) x for the system of the last factor() call (for checks and tests).
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix36 = Eigen::Matrix<double, 3, 6>;
  using Matrix63 = Eigen::Matrix<double, 6, 3>;
  struct Joint {
    // The system.
    Matrix63 twists;                     ///< the joint's three angles' twists
    Matrix6d own, to_next, to_previous;  ///< same-link term, pair with the next and with the previous link
    Eigen::Matrix3d load, within;        ///< load stiffness S, and its part among the joint's own angles
    Eigen::Vector3d stiffness;           ///< diag(K)
    // The elimination.
    Eigen::PartialPivLU<Eigen::Matrix3d> pivot;
    Matrix36 gain;                                   ///< x = gain v_parent + offset
    Matrix63 force_per_angle, next_force_per_angle;  ///< Phi t, N t_next
    Eigen::Matrix3d load_per_angle;  ///< how this joint's angles change g for the earlier joints
  };
  std::vector<Joint> joints_;
};

}  // namespace stylet
