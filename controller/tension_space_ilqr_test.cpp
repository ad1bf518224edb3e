#include "controller/tension_space_ilqr.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "controller/bilinear_mpc.hpp"

namespace stylet {
namespace {

MpcSettings tensionSpace(const char* algorithm) {
  MpcSettings s;
  s.input_space = InputSpace::tendon_tensions;
  s.position_weight = Eigen::Vector3d(100, 100, 100);
  s.horizon = 20;
  s.tension_change_weight = 20.0;
  s.max_tension_rate_N_per_s = 20.0;
  s.solver.algorithm = algorithm;
  s.solver.relative_cost_tolerance = 1e-14;
  s.solver.relative_x_tolerance = 1e-12;
  s.solver.max_evaluations = 5000;
  return s;
}

// From cold, on problems where tensions sit at their bounds and inside them, both solvers reach the same
// optimum of the same cost.
TEST(TensionSpaceIlqr, ReachesTheNloptOptimumOfTheSameProblem) {
  const std::vector<Eigen::Vector3d> targets = {{0, 25, 180}, {5, -15, 40}, {-3, 2, 30}, {40, 0, 60}};
  const std::vector<Eigen::Vector3d> applied = {{0, 0, 0}, {2.5, 0.3, 6.0}, {7, 7, 7}, {1, 0, 0}};
  for (std::size_t c = 0; c < targets.size(); ++c) {
    BilinearMpc nlopt(tensionSpace("LD_LBFGS"), TensionMapping{});
    BilinearMpc ilqr(tensionSpace(kBoxIlqrAlgorithm), TensionMapping{});
    const TipState x =
        makeTipState(Eigen::Vector3d(0.5, -0.2, 10.0), Eigen::Vector3d(0.05, -0.02, 1.0).normalized());
    Eigen::Matrix3Xd preview(3, nlopt.previewLength());
    for (int i = 0; i < preview.cols(); ++i) preview.col(i) = targets[c] + Eigen::Vector3d(0, 0, 0.5 * i);
    nlopt.setAppliedTensions(applied[c]);
    ilqr.setAppliedTensions(applied[c]);
    const MpcStepResult a = nlopt.solve(x, preview);
    const MpcStepResult b = ilqr.solve(x, preview);
    EXPECT_EQ(b.status, MpcStatus::converged) << c;
    EXPECT_NEAR(b.cost, a.cost, 1e-6 * (1.0 + a.cost)) << c;
    // The plan as NLopt evaluates it (from the same applied tensions: solve() took its own as applied): the
    // solver's cost is the problem's cost.
    nlopt.setAppliedTensions(applied[c]);
    Eigen::VectorXd unused(ilqr.decisionSize());
    EXPECT_NEAR(nlopt.evaluateCost(x, preview, ilqr.lastDecision(), unused, false), b.cost,
                1e-9 * (1.0 + b.cost))
        << c;
    EXPECT_LT((a.tensions.tensions_N - b.tensions.tensions_N).norm(), 1e-3) << c;
    EXPECT_NEAR(a.virtual_input(0), b.virtual_input(0), 1e-3) << c;
  }
}

TEST(TensionSpaceIlqr, KeepsTheBoundsAndTheRateInAClosedLoopAndReachesTheTarget) {
  BilinearMpc mpc(tensionSpace(kBoxIlqrAlgorithm), TensionMapping{});
  const TensionMapping plant;
  const Eigen::Vector3d target(5, -15, 150);
  TipState x = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = target;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  for (int k = 0; k < 260; ++k) {
    const MpcStepResult r = mpc.solve(x, preview);
    ASSERT_FALSE(mpcStatusIsFailure(r.status)) << k;
    EXPECT_LE((r.tensions.tensions_N - applied).cwiseAbs().maxCoeff(), 1.0 + 1e-12) << k;
    EXPECT_GE(mpc.lastDecision().minCoeff(), -1.0) << k;
    applied = r.tensions.tensions_N;
    EXPECT_GE(applied.minCoeff(), 0.0);
    EXPECT_LE(applied.maxCoeff(), 7.0);
    x = stepTipState(x, plant.virtualInputFromTensions(r.virtual_input(0), applied), 0.05,
                     Discretization::euler_normalized);
  }
  EXPECT_LT((tipPosition(x) - target).norm(), 0.1);
}

TEST(TensionSpaceIlqr, IsOnlyForTheTensionSpace) {
  MpcSettings s = tensionSpace(kBoxIlqrAlgorithm);
  s.input_space = InputSpace::virtual_rates;
  EXPECT_THROW(BilinearMpc(s, TensionMapping{}), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
