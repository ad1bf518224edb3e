#include "apps/study/convergence_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

// x(h) = x* + a h^p along a fixed direction: levels at h, h/r, h/r^2, ...
std::vector<Eigen::VectorXd> levelsOf(double p, double r, int count, Eigen::Vector3d exact,
                                      Eigen::Vector3d a) {
  std::vector<Eigen::VectorXd> levels;
  for (int k = 0; k < count; ++k) levels.push_back(exact + a * std::pow(1.0 / std::pow(r, k), p));
  return levels;
}

TEST(ConvergenceAnalysis, RecoversTheOrderAndTheDefaultsErrorOfAPowerLaw) {
  const Eigen::Vector3d exact(1, 2, 3), a(0.03, -0.04, 0);  // the default (h = 1) is 0.05 off
  for (double p : {1.0, 2.0, 0.8}) {
    const ConvergenceEstimate e = estimateConvergence(levelsOf(p, 2.0, 4, exact, a), 2.0);
    ASSERT_EQ(e.orders.size(), 2u);
    EXPECT_NEAR(*e.orders[0], p, 1e-9);
    EXPECT_NEAR(*e.orders[1], p, 1e-9);
    EXPECT_FALSE(e.oscillating);
    EXPECT_TRUE(e.asymptotic);
    EXPECT_NEAR(e.error_bound, 0.05, 1e-9);  // Richardson is exact for a pure power law
    EXPECT_TRUE(e.signed_error.isApprox(-a, 1e-9));
  }
  const ConvergenceEstimate hundredfold = estimateConvergence(levelsOf(1.0, 100.0, 3, exact, a), 100.0);
  EXPECT_NEAR(*hundredfold.orders[0], 1.0, 1e-9);
  EXPECT_NEAR(hundredfold.error_bound, 0.05, 1e-9);
}

TEST(ConvergenceAnalysis, ChangesThatTurnBackAreAnOscillationBoundedByTheFarthestLevel) {
  const Eigen::Vector3d base(0, 0, 100);
  const std::vector<Eigen::VectorXd> levels = {base, base + Eigen::Vector3d(0.004, 0, 0),
                                               base + Eigen::Vector3d(0.001, 0, 0),
                                               base + Eigen::Vector3d(0.003, 0, 0)};
  const ConvergenceEstimate e = estimateConvergence(levels, 2.0);
  EXPECT_TRUE(e.oscillating);
  EXPECT_FALSE(e.asymptotic);
  EXPECT_NEAR(e.error_bound, 0.004, 1e-12);
  EXPECT_NEAR(e.signed_error.x(), 0.004, 1e-12);
}

TEST(ConvergenceAnalysis, ChangesAtTheToleranceGiveNoOrderAndTheFirstChangeAsTheError) {
  const Eigen::Vector3d base(5, 5, 5);
  const std::vector<Eigen::VectorXd> levels = {base, base + Eigen::Vector3d(2e-7, 0, 0),
                                               base + Eigen::Vector3d(3e-7, 0, 0)};
  const ConvergenceEstimate e = estimateConvergence(levels, 100.0);
  ASSERT_EQ(e.orders.size(), 1u);
  EXPECT_FALSE(e.orders[0].has_value());
  EXPECT_FALSE(e.asymptotic);
  EXPECT_NEAR(e.error_bound, 2e-7, 1e-15);
}

TEST(ConvergenceAnalysis, ASlowOrderIsReportedButTwoLevelsGiveOnlyTheirChange) {
  // p = 0.05: below 0.1 the extrapolation factor r^p / (r^p - 1) explodes; the change itself is reported.
  const ConvergenceEstimate slow =
      estimateConvergence(levelsOf(0.05, 2.0, 3, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0)), 2.0);
  EXPECT_NEAR(*slow.orders[0], 0.05, 1e-9);
  EXPECT_FALSE(slow.asymptotic);
  EXPECT_NEAR(slow.error_bound, slow.changes[0], 1e-12);
  const ConvergenceEstimate two =
      estimateConvergence({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0.01, 0)}, 2.0);
  EXPECT_TRUE(two.orders.empty());
  EXPECT_NEAR(two.error_bound, 0.01, 1e-12);
  EXPECT_THROW(estimateConvergence({Eigen::Vector3d::Zero()}, 2.0), std::invalid_argument);
  EXPECT_THROW(estimateConvergence({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace stylet
