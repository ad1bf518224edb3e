#include "controller/bilinear_mpc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace stylet {
namespace {

double closedLoopFinalError(MpcSettings settings, const Eigen::Vector3d& target, Discretization plant,
                            int steps = 210) {
  BilinearMpc mpc(settings, TensionMapping{});
  const TensionMapping plant_mapping;
  TipState x = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = target;
  for (int k = 0; k < steps; ++k) {
    const MpcStepResult r = mpc.solve(x, preview);
    EXPECT_FALSE(mpcStatusIsFailure(r.status));
    const VirtualInput applied =
        settings.input_space == InputSpace::virtual_rates
            ? r.virtual_input
            : plant_mapping.virtualInputFromTensions(r.virtual_input(0), r.tensions.tensions_N);
    x = stepTipState(x, applied, settings.sample_time_s, plant);
  }
  return (tipPosition(x) - target).norm();
}

TEST(BilinearMpc, CostGradientMatchesFiniteDifferences) {
  for (const auto space : {InputSpace::virtual_rates, InputSpace::tendon_tensions}) {
    for (const auto model :
         {Discretization::euler, Discretization::euler_normalized, Discretization::exact}) {
      MpcSettings s;
      s.input_space = space;
      s.prediction_model = model;
      s.tension_change_weight = 0.3;  // the change penalty's terms, from the applied tensions on
      BilinearMpc mpc(s, TensionMapping{});
      mpc.setAppliedTensions(Eigen::Vector3d(1.0, 2.5, 0.2));
      const TipState x = makeTipState(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 1).normalized());
      Eigen::Matrix3Xd ref(3, mpc.previewLength());
      for (int i = 0; i < ref.cols(); ++i) ref.col(i) = Eigen::Vector3d(2.0 + i, -1.0, 5.0 + 2 * i);
      Eigen::VectorXd z(mpc.decisionSize());
      for (int i = 0; i < z.size(); ++i)
        z(i) = 0.5 + 0.37 * std::sin(1.3 * i) * ((i % (space == InputSpace::virtual_rates ? 3 : 4)) ? 1 : 20);
      Eigen::VectorXd gradient(z.size()), unused(z.size()), fd(z.size());
      mpc.evaluateCost(x, ref, z, gradient, true);
      for (int i = 0; i < z.size(); ++i) {
        Eigen::VectorXd plus = z, minus = z;
        const double h = 1e-6;
        plus(i) += h;
        minus(i) -= h;
        fd(i) =
            (mpc.evaluateCost(x, ref, plus, unused, false) - mpc.evaluateCost(x, ref, minus, unused, false)) /
            (2 * h);
      }
      EXPECT_LT((gradient - fd).norm() / fd.norm(), 1e-6)
          << inputSpaceName(space) << " " << discretizationName(model);
    }
  }
}

// The paper's Sec. IV-A numbers are reproduced with the Euler step renormalised (docs/paper.md).
TEST(BilinearMpc, ReachesThePaperTargetsWithThePaperErrors) {
  const MpcSettings paper;
  EXPECT_NEAR(closedLoopFinalError(paper, {5, -15, 150}, Discretization::euler_normalized), 0.144, 0.005);
  EXPECT_NEAR(closedLoopFinalError(paper, {-25, 10, 190}, Discretization::euler_normalized), 0.137, 0.005);
  EXPECT_NEAR(closedLoopFinalError(paper, {35, 40, 230}, Discretization::euler_normalized), 0.077, 0.005);
}

TEST(BilinearMpc, TensionAwareReachesThePaperTargets) {
  MpcSettings s;
  s.input_space = InputSpace::tendon_tensions;
  s.position_weight = Eigen::Vector3d(100, 100, 100);
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(5, -15, 150), Eigen::Vector3d(-25, 10, 190), Eigen::Vector3d(35, 40, 230)}) {
    EXPECT_LT(closedLoopFinalError(s, target, Discretization::euler_normalized), 0.1);
  }
}

TEST(BilinearMpc, TensionAwarePlanStaysWithinTendonLimits) {
  MpcSettings s;
  s.input_space = InputSpace::tendon_tensions;
  BilinearMpc mpc(s, TensionMapping{});
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = Eigen::Vector3d(40, 0, 60);  // far beyond the tendons' reach
  const MpcStepResult r = mpc.solve(makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), preview);
  EXPECT_GE(mpc.lastDecision().minCoeff(), -1.0);
  for (int i = 0; i < mpc.horizon(); ++i) {
    const Eigen::Vector3d tau = mpc.lastDecision().segment<3>(4 * i + 1);
    EXPECT_GE(tau.minCoeff(), 0.0);
    EXPECT_LE(tau.maxCoeff(), 7.0);
  }
  // Toward +x needs d' ~ (-u_y, u_x) with u_y < 0, i.e. kappa_y < 0: mostly tendon 3 (at 240 degrees).
  EXPECT_LT(r.tensions.achieved_curvature_per_mm.y(), 0.0);
  EXPECT_GT(r.tensions.tensions_N(2), r.tensions.tensions_N(0));
  EXPECT_GT(r.tensions.tensions_N(2), r.tensions.tensions_N(1));
}

// Every applied command keeps the rate from the one before, from zero tension at start-up on, and after the
// host says it applied something else (a held or clamped command).
TEST(BilinearMpc, TheRateLimitHoldsAtEveryStepAndTheTargetIsStillReached) {
  MpcSettings s;
  s.input_space = InputSpace::tendon_tensions;
  s.position_weight = Eigen::Vector3d(100, 100, 100);
  s.horizon = 20;
  s.tension_change_weight = 1.0;
  s.max_tension_rate_N_per_s = 20.0;  // 1 N per 50 ms step
  BilinearMpc mpc(s, TensionMapping{});
  const TensionMapping plant_mapping;
  const Eigen::Vector3d target(5, -15, 150);
  TipState x = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = target;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  double largest_change_N = 0.0;
  for (int k = 0; k < 260; ++k) {
    if (k == 100) {  // the host held an older command: the bound is kept from what it says it applied
      applied = Eigen::Vector3d(0.0, 7.0, 0.0);
      mpc.setAppliedTensions(applied);
    }
    const MpcStepResult r = mpc.solve(x, preview);
    ASSERT_FALSE(mpcStatusIsFailure(r.status)) << k;
    largest_change_N = std::max(largest_change_N, (r.tensions.tensions_N - applied).cwiseAbs().maxCoeff());
    applied = r.tensions.tensions_N;
    x = stepTipState(x, plant_mapping.virtualInputFromTensions(r.virtual_input(0), applied), s.sample_time_s,
                     Discretization::euler_normalized);
  }
  EXPECT_LE(largest_change_N, 1.0 + 1e-12);
  EXPECT_GT(largest_change_N, 0.5);  // the bound was reached, so it was the bound that held the change
  EXPECT_LT((tipPosition(x) - target).norm(), 0.1);
}

TEST(BilinearMpc, ALowerRateLimitTightensAndAHigherOneDoesNot) {
  MpcSettings s;
  s.input_space = InputSpace::tendon_tensions;
  s.max_tension_rate_N_per_s = 20.0;
  BilinearMpc mpc(s, TensionMapping{});
  mpc.limitTensionRate(50.0);
  EXPECT_EQ(mpc.tensionRateLimit(), 20.0);
  mpc.limitTensionRate(4.0);
  EXPECT_EQ(mpc.tensionRateLimit(), 4.0);
  EXPECT_THROW(mpc.limitTensionRate(0.0), std::invalid_argument);
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = Eigen::Vector3d(40, 0, 60);  // wants tendon 3 at its maximum at once
  const MpcStepResult r = mpc.solve(makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), preview);
  EXPECT_LE(r.tensions.tensions_N.maxCoeff(), 4.0 * s.sample_time_s + 1e-12);
  EXPECT_NEAR(r.tensions.tensions_N(2), 4.0 * s.sample_time_s, 1e-9);
}

TEST(BilinearMpc, HeldModeIgnoresTheFuture) {
  MpcSettings s;
  s.reference_mode = ReferenceMode::held;
  BilinearMpc held(s, TensionMapping{});
  Eigen::Matrix3Xd a(3, held.previewLength()), b(3, held.previewLength());
  a.colwise() = Eigen::Vector3d(0, 0, 5);
  b = a;
  b.rightCols(held.previewLength() - 1).colwise() = Eigen::Vector3d(10, 10, 50);
  const TipState x = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const VirtualInput ua = held.solve(x, a).virtual_input;
  held.reset();
  const VirtualInput ub = held.solve(x, b).virtual_input;
  EXPECT_LT((ua - ub).norm(), 1e-12);
}

TEST(BilinearMpc, NonFiniteMeasurementIsRejected) {
  BilinearMpc mpc(MpcSettings{}, TensionMapping{});
  Eigen::Matrix3Xd preview = Eigen::Matrix3Xd::Zero(3, mpc.previewLength());
  TipState x = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  x(0) = std::nan("");
  const MpcStepResult r = mpc.solve(x, preview);
  EXPECT_EQ(r.status, MpcStatus::invalid_input);
  EXPECT_EQ(r.virtual_input, VirtualInput::Zero());
}

TEST(BilinearMpc, InvalidSettingsThrow) {
  const auto make = [](auto edit) {
    MpcSettings s;
    edit(s);
    return BilinearMpc(s, TensionMapping{});
  };
  EXPECT_THROW(make([](MpcSettings& s) { s.horizon = 0; }), std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.sample_time_s = -1; }), std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.position_weight = Eigen::Vector3d::Zero(); }),
               std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.min_insertion_speed_mm_per_s = 30; }), std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.solver.algorithm = "LD_NOPE"; }), std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.solver.algorithm = "GN_DIRECT"; }), std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.max_tension_rate_N_per_s = 0.0; }), std::invalid_argument);
  EXPECT_THROW(make([](MpcSettings& s) { s.tension_change_weight = -1.0; }), std::invalid_argument);
}

TEST(BilinearMpc, EveryGradientAlgorithmReachesTheSameAnswer) {
  for (const char* algorithm : {"LD_MMA", "LD_LBFGS", "LD_SLSQP", "LD_CCSAQ"}) {
    MpcSettings s;
    s.solver.algorithm = algorithm;
    EXPECT_NEAR(closedLoopFinalError(s, {5, -15, 150}, Discretization::euler_normalized), 0.144, 0.005)
        << algorithm;
  }
}

}  // namespace
}  // namespace stylet
