#pragma once
/// @file
/// A box-constrained iterative LQR (Gauss-Newton DDP) for the tension-space MPC problem of bilinear_mpc.hpp.
///
/// NLopt's general methods rebuild the problem's curvature from gradients at every solve; when the measured
/// state moves by noise from one solve to the next the warm start is no longer close and they need tens of
/// evaluations. This solver uses the problem's structure instead: the cost is a sum of squares of stage
/// errors, so its Gauss-Newton Hessian comes from the same step Jacobians the adjoint uses, and a Riccati
/// recursion solves each Gauss-Newton step in O(N) with a 4-variable box QP per stage (as box-DDP,
/// Tassa et al. 2014). The state carries the previous stage's tensions, so the change penalty is a stage
/// cost. Same problem, same optimum as BilinearMpc's NLopt path (tested); only how it is found differs.

#include <Eigen/Core>
#include <vector>

#include "controller/geometric_model.hpp"
#include "controller/tension_mapping.hpp"

namespace stylet {

/// The tension-space problem of one receding-horizon step.
struct TensionSpaceProblem {
  int horizon = 5;
  double sample_time_s = 0.05;
  Discretization prediction_model = Discretization::euler_normalized;
  Eigen::Vector3d position_weight{100.0, 100.0, 100.0};  ///< diag Q [1/mm^2]
  double speed_weight = 1.0;                             ///< r_s [s^2/mm^2]
  double tension_weight = 1e-3;                          ///< r_tau [1/N^2]
  double tension_change_weight = 0.0;                    ///< r_dtau [1/N^2]
};

struct IlqrOutcome {
  double cost = 0.0;
  int rollouts = 0;  ///< forward simulations of the horizon (comparable to NLopt's evaluations)
  int iterations = 0;
  bool converged = false;
};

class TensionSpaceIlqr final {
 public:
  TensionSpaceIlqr(const TensionSpaceProblem& problem, const TensionMapping& mapping);

  /// Improves decision (stage i at 4 i: u_s, tau_1..3) in place within [lower, upper] from initial_state, the
  /// reference (horizon + 1 columns) and the tensions applied now. Stops when an iteration lowers the cost
  /// by less than relative_cost_tolerance x |J|, or after max_rollouts rollouts. Allocates nothing.
  IlqrOutcome solve(const TipState& initial_state, const Eigen::Matrix3Xd& reference_mm,
                    const Eigen::Vector3d& applied_tensions_N, const Eigen::VectorXd& lower,
                    const Eigen::VectorXd& upper, Eigen::VectorXd& decision, double relative_cost_tolerance,
                    int max_rollouts);

 private:
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;
  using Matrix9 = Eigen::Matrix<double, 9, 9>;
  using Matrix49 = Eigen::Matrix<double, 4, 9>;
  using Matrix94 = Eigen::Matrix<double, 9, 4>;

  /// The nominal trajectory of decision: its states and each stage's Jacobians. Returns its cost.
  double rollout(const Eigen::VectorXd& decision);
  /// The candidate of the line search, from the nominal one and the gains; returns its cost.
  double rolloutCandidate(double step, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  /// Riccati recursion with a box QP per stage; false when a stage's Hessian is not positive definite.
  bool backwardPass(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double regularization);
  double stageCost(int stage, const TipState& state, const Eigen::Vector3d& previous_tensions,
                   const Vector4& v) const;

  TensionSpaceProblem problem_;
  TensionMapping mapping_;
  // Problem data and workspace, sized once.
  TipState initial_state_;
  Eigen::Matrix3Xd reference_;
  Eigen::Vector3d applied_;
  Eigen::VectorXd nominal_decision_, candidate_decision_;
  std::vector<TipState> states_, candidate_states_;
  std::vector<Matrix6d> state_jacobians_, candidate_state_jacobians_;
  std::vector<Eigen::Matrix<double, 6, 4>> input_jacobians_, candidate_input_jacobians_;
  std::vector<Vector4> feedforward_;
  std::vector<Matrix49> feedback_;
  double expected_linear_ = 0.0, expected_quadratic_ = 0.0;  // the model's reduction: a step + b step^2
};

}  // namespace stylet
