#include "controller/geometric_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace stylet {
namespace {

TipState randomState(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return makeTipState(Eigen::Vector3d(n(rng), n(rng), n(rng)) * 10.0,
                      Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
}

TEST(GeometricModel, Eq5MatricesEqualElementWiseEq3) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const TipState s = randomState(rng);
    const VirtualInput in(u(rng), u(rng), u(rng));
    const double dx = s(3), dy = s(4), dz = s(5), us = in(0), ux = in(1), uy = in(2);
    TipState elementwise;
    elementwise << us * dx, us * dy, us * dz, -dz * uy, dz * ux, dx * uy - dy * ux;  // eq. 3
    const TipState bilinear =
        (us * bilinearMatrixB1() + ux * bilinearMatrixB2() + uy * bilinearMatrixB3()) * s;
    EXPECT_LT((bilinear - elementwise).norm(), 1e-12);
    EXPECT_LT((tipStateDerivative(s, in) - elementwise).norm(), 1e-12);
  }
}

TEST(GeometricModel, BendingActsInWorldFrame) {
  // d' = d x (u_x, u_y, 0): a tip along +z bends toward (-u_y, u_x).
  const TipState s = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const TipState derivative = tipStateDerivative(s, VirtualInput(0.0, 1.0, 2.0));
  EXPECT_NEAR(derivative(3), -2.0, 1e-15);
  EXPECT_NEAR(derivative(4), 1.0, 1e-15);
}

TEST(GeometricModel, ExactKeepsUnitDirectionAndMatchesFineIntegration) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    const TipState s = randomState(rng);
    const VirtualInput in(20.0 + u(rng), u(rng), u(rng));
    const double T = 0.05;
    const TipState exact = stepTipState(s, in, T, Discretization::exact);
    EXPECT_NEAR(tipDirection(exact).norm(), 1.0, 1e-14);
    // Classical RK4 with 2000 substeps as the reference solution.
    TipState x = s;
    const int n = 2000;
    const double h = T / n;
    for (int i = 0; i < n; ++i) {
      const TipState k1 = tipStateDerivative(x, in), k2 = tipStateDerivative(x + h / 2 * k1, in);
      const TipState k3 = tipStateDerivative(x + h / 2 * k2, in), k4 = tipStateDerivative(x + h * k3, in);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_LT((exact - x).norm(), 1e-10);
  }
}

TEST(GeometricModel, ExactIsSmoothThroughZeroBending) {
  const TipState s = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const TipState straight = stepTipState(s, VirtualInput(20.0, 0.0, 0.0), 0.05, Discretization::exact);
  EXPECT_LT((straight - makeTipState(Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::UnitZ())).norm(), 1e-15);
  const TipState tiny = stepTipState(s, VirtualInput(20.0, 1e-9, 0.0), 0.05, Discretization::exact);
  EXPECT_NEAR(tiny(2), 1.0, 1e-12);
}

TEST(GeometricModel, EulerGrowsDirectionAsPredicted) {
  // For a skew generator |d+|^2 = |d|^2 + Ts^2 |d x w|^2.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    const TipState s = randomState(rng);
    const VirtualInput in(u(rng), u(rng), u(rng));
    const double T = 0.05;
    const TipState next = stepTipState(s, in, T, Discretization::euler);
    const Eigen::Vector3d w(in(1), in(2), 0.0);
    const double predicted = 1.0 + T * T * tipDirection(s).cross(w).squaredNorm();
    EXPECT_NEAR(tipDirection(next).squaredNorm(), predicted, 1e-12);
    EXPECT_GE(tipDirection(next).norm(), 1.0 - 1e-15);
    EXPECT_NEAR(tipDirection(stepTipState(s, in, T, Discretization::euler_normalized)).norm(), 1.0, 1e-14);
  }
}

TEST(GeometricModel, StepJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const auto d : {Discretization::euler, Discretization::euler_normalized, Discretization::exact}) {
    for (int trial = 0; trial < 10; ++trial) {
      const TipState s = randomState(rng);
      const VirtualInput in(15.0 + u(rng), u(rng), u(rng));
      const TipStepLinearization lin = linearizeTipStep(s, in, 0.05, d);
      EXPECT_LT((lin.next_state - stepTipState(s, in, 0.05, d)).norm(), 1e-12);
      const double h = 1e-6;
      for (int i = 0; i < 6; ++i) {
        TipState plus = s, minus = s;
        plus(i) += h;
        minus(i) -= h;
        const TipState fd = (stepTipState(plus, in, 0.05, d) - stepTipState(minus, in, 0.05, d)) / (2 * h);
        EXPECT_LT((lin.wrt_state.col(i) - fd).norm(), 1e-7) << discretizationName(d) << " state " << i;
      }
      for (int i = 0; i < 3; ++i) {
        VirtualInput plus = in, minus = in;
        plus(i) += h;
        minus(i) -= h;
        const TipState fd = (stepTipState(s, plus, 0.05, d) - stepTipState(s, minus, 0.05, d)) / (2 * h);
        EXPECT_LT((lin.wrt_input.col(i) - fd).norm(), 1e-7) << discretizationName(d) << " input " << i;
      }
    }
  }
}

TEST(GeometricModel, ParsesDiscretizationNames) {
  for (const auto d : {Discretization::euler, Discretization::euler_normalized, Discretization::exact}) {
    EXPECT_EQ(parseDiscretization(discretizationName(d)), d);
  }
  EXPECT_FALSE(parseDiscretization("rk4").has_value());
}

}  // namespace
}  // namespace stylet
