// The MPC's clearance constraints: exact gradients, a plan that keeps its distance where the unconstrained
// one would not, and infeasibility said, not hidden.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controller/bilinear_mpc.hpp"

namespace stylet {
namespace {

// A ball as an obstacle: the tip's centerline keeps `required` from its surface.
ClearanceConstraint ball(const Eigen::Vector3d& center, double radius, double required) {
  ClearanceConstraint c;
  c.name = "ball";
  c.required_mm = required;
  c.signed_distance = [center, radius](const Eigen::Vector3d& p, Eigen::Vector3d& gradient) {
    gradient = (p - center).normalized();
    return (p - center).norm() - radius;
  };
  return c;
}

MpcSettings settingsFor(InputSpace space) {
  MpcSettings s;
  s.input_space = space;
  s.position_weight = {100, 100, 100};
  s.solver.algorithm = "LD_MMA";
  return s;
}

TEST(BilinearMpcClearance, TheConstraintGradientMatchesFiniteDifferencesInBothInputSpaces) {
  for (const auto space : {InputSpace::virtual_rates, InputSpace::tendon_tensions}) {
    BilinearMpc mpc(settingsFor(space), TensionMapping{});
    mpc.setClearanceConstraints({ball({3, 1, 12}, 2.0, 1.5), ball({-4, 0, 20}, 3.0, 0.5)});
    Eigen::Matrix3Xd preview(3, mpc.previewLength());
    preview.colwise() = Eigen::Vector3d(0, 0, 30);
    Eigen::VectorXd unused = Eigen::VectorXd::Zero(mpc.decisionSize());
    mpc.evaluateCost(makeTipState({0.5, -0.2, 8}, Eigen::Vector3d(0.1, 0.05, 1).normalized()), preview,
                     unused, unused, false);  // sets the initial state the constraints start from
    const int n = mpc.decisionSize(), m = 2 * mpc.horizon();
    Eigen::VectorXd z(n);
    for (int i = 0; i < n; ++i)
      z(i) = 0.3 + 0.25 * std::sin(1.7 * i) * (i % (space == InputSpace::virtual_rates ? 3 : 4) ? 1 : 30);
    Eigen::VectorXd values(m), plus_values(m), minus_values(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(m, n);
    mpc.evaluateClearance(z.data(), values.data(), jacobian.data());
    double largest_error = 0.0;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd plus = z, minus = z;
      plus(j) += 1e-6;
      minus(j) -= 1e-6;
      mpc.evaluateClearance(plus.data(), plus_values.data(), nullptr);
      mpc.evaluateClearance(minus.data(), minus_values.data(), nullptr);
      const Eigen::VectorXd numeric = (plus_values - minus_values) / 2e-6;
      largest_error = std::max(largest_error, (jacobian.col(j) - numeric).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(largest_error, 1e-6) << inputSpaceName(space);
    EXPECT_GT(jacobian.cwiseAbs().maxCoeff(), 1e-3);  // the test sees non-trivial sensitivities
  }
}

// Closes the loop on the MPC's own model: the smallest clearance the tip had over the run.
struct LoopResult {
  double smallest_clearance_mm = 1e9, final_error_mm = 0.0;
  bool infeasible = false;
};
LoopResult closedLoop(BilinearMpc& mpc, const Eigen::Vector3d& target, const Eigen::Vector3d& center,
                      double radius, int steps) {
  const TensionMapping plant_mapping;
  TipState x = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = target;
  LoopResult result;
  for (int k = 0; k < steps; ++k) {
    const MpcStepResult r = mpc.solve(x, preview);
    if (r.status == MpcStatus::infeasible) {
      result.infeasible = true;
      break;
    }
    const VirtualInput applied =
        mpc.settings().input_space == InputSpace::virtual_rates
            ? r.virtual_input
            : plant_mapping.virtualInputFromTensions(r.virtual_input(0), r.tensions.tensions_N);
    x = stepTipState(x, applied, mpc.settings().sample_time_s, mpc.settings().prediction_model);
    result.smallest_clearance_mm =
        std::min(result.smallest_clearance_mm, (tipPosition(x) - center).norm() - radius);
  }
  result.final_error_mm = (tipPosition(x) - target).norm();
  return result;
}

TEST(BilinearMpcClearance, ThePlanKeepsItsDistanceFromABallThatTheUnconstrainedOneCrosses) {
  // A ball beside the straight line to the target, 0.2 mm closer to it than the required 3 mm. The tension
  // space bends at most ~2.2e-3 1/mm: it needs a 20-stage (20 mm) look-ahead to move 0.2 mm aside in time.
  const Eigen::Vector3d target(0, 0, 120), center(4.0 + 2.8, 0, 60);
  const double radius = 4.0, required = 3.0;
  for (const auto space : {InputSpace::virtual_rates, InputSpace::tendon_tensions}) {
    MpcSettings s = settingsFor(space);
    if (space == InputSpace::tendon_tensions) s.horizon = 20;
    BilinearMpc free(s, TensionMapping{});
    const LoopResult unconstrained = closedLoop(free, target, center, radius, 160);
    EXPECT_LT(unconstrained.smallest_clearance_mm, required - 0.1) << inputSpaceName(space);
    BilinearMpc kept(s, TensionMapping{});
    kept.setClearanceConstraints({ball(center, radius, required)});
    const LoopResult constrained = closedLoop(kept, target, center, radius, 160);
    EXPECT_FALSE(constrained.infeasible) << inputSpaceName(space);
    EXPECT_GE(constrained.smallest_clearance_mm, required - 1e-3) << inputSpaceName(space);
    EXPECT_LT(constrained.final_error_mm, 0.5) << inputSpaceName(space);
  }
}

TEST(BilinearMpcClearance, WithNoFeasiblePlanTheStatusSaysSoAndNamesTheConstraintAndStage) {
  MpcSettings s = settingsFor(InputSpace::virtual_rates);
  s.min_insertion_speed_mm_per_s = 5.0;  // it cannot stop or back out
  BilinearMpc mpc(s, TensionMapping{});
  mpc.setClearanceConstraints({ball({0, 0, 3}, 2.0, 1.0)});  // dead ahead, 1 mm from the required distance
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = Eigen::Vector3d(0, 0, 50);
  const MpcStepResult r = mpc.solve(makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), preview);
  EXPECT_EQ(r.status, MpcStatus::infeasible);
  EXPECT_TRUE(mpcStatusIsFailure(r.status));
  EXPECT_GT(r.clearance_shortfall_mm, 0.0);
  EXPECT_EQ(r.limiting_constraint, 0);
  EXPECT_GE(r.limiting_stage, 1);
}

TEST(BilinearMpcClearance, AnAlgorithmWithoutInequalityConstraintsIsRefused) {
  MpcSettings s = settingsFor(InputSpace::virtual_rates);
  s.solver.constrained_algorithm = "LD_LBFGS";
  EXPECT_THROW(BilinearMpc(s, TensionMapping{}), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
