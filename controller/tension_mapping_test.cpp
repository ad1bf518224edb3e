#include "controller/tension_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace stylet {
namespace {

TEST(TensionMapping, ForwardMatchesEq11) {
  TensionMappingParameters p;
  p.tendon_angle_offset_rad = 0.3;
  const TensionMapping mapping(p);
  const Eigen::Vector3d tau(1.0, 2.5, 4.0);
  double kx = 0, ky = 0;
  for (int j = 0; j < 3; ++j) {
    const double angle = 2 * std::numbers::pi * j / 3 - 0.3;
    kx += std::cos(angle) * 3.7e-4 * tau(j);
    ky += std::sin(angle) * 3.7e-4 * tau(j);
  }
  EXPECT_NEAR(mapping.curvatureFromTensions(tau).x(), kx, 1e-15);
  EXPECT_NEAR(mapping.curvatureFromTensions(tau).y(), ky, 1e-15);
  const VirtualInput u = mapping.virtualInputFromTensions(20.0, tau);
  EXPECT_NEAR(u(1), 20.0 * kx, 1e-14);
}

TEST(TensionMapping, RoundTripsReachableCurvatureWithLeastTension) {
  const TensionMapping mapping;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), radius(0.0, 1.9e-3);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = angle(rng), r = radius(rng);
    const Eigen::Vector2d kappa(r * std::cos(a), r * std::sin(a));
    const TensionRequest request = mapping.tensionsForCurvature(kappa);
    ASSERT_TRUE(request.reachable);
    EXPECT_LT((mapping.curvatureFromTensions(request.tensions_N) - kappa).norm(), 1e-12);
    EXPECT_GE(request.tensions_N.minCoeff(), 0.0);
    EXPECT_LE(request.tensions_N.maxCoeff(), 7.0);
    EXPECT_NEAR(request.tensions_N.minCoeff(), 0.0, 1e-9);  // no common-mode tension wasted
  }
}

TEST(TensionMapping, UnreachableRequestSaturatesAndIsFlagged) {
  const TensionMapping mapping;
  // Along tendon 1 (angle 0) the limit is 7 N * 3.7e-4 = 2.59e-3 1/mm.
  const TensionRequest request = mapping.tensionsForCurvature(Eigen::Vector2d(5e-3, 0.0));
  EXPECT_FALSE(request.reachable);
  EXPECT_TRUE(request.saturated[0]);
  EXPECT_NEAR(request.tensions_N(0), 7.0, 1e-12);
  EXPECT_NEAR(request.achieved_curvature_per_mm.x(), 2.59e-3, 1e-12);
  EXPECT_LE(request.tensions_N.maxCoeff(), 7.0);
}

TEST(TensionMapping, ReachableSetIsTheHexagon) {
  // Vertices (radius 7 N * 3.7e-4 = 2.59e-3 1/mm) lie along each tendon and opposite each tendon (two
  // tendons saturated); the edge midpoints, 30 degrees off, are the worst directions: 2.59e-3 cos 30.
  const TensionMapping mapping;
  const TensionRequest opposite = mapping.tensionsForCurvature(Eigen::Vector2d(-1.0, 0.0));
  EXPECT_NEAR(opposite.achieved_curvature_per_mm.norm(), 2.59e-3, 1e-9);
  EXPECT_TRUE(opposite.saturated[1] && opposite.saturated[2]);
  const double a = std::numbers::pi / 6;
  const TensionRequest edge = mapping.tensionsForCurvature(Eigen::Vector2d(std::cos(a), std::sin(a)));
  EXPECT_NEAR(edge.achieved_curvature_per_mm.norm(), 2.59e-3 * std::cos(a), 1e-9);
  EXPECT_NEAR(std::atan2(edge.achieved_curvature_per_mm.y(), edge.achieved_curvature_per_mm.x()), a, 1e-9);
}

TEST(TensionMapping, ZeroInsertionSpeedGivesFiniteTensions) {
  const TensionMapping mapping;
  const TensionRequest bend = mapping.tensionsForVirtualInput(VirtualInput(0.0, 1.0, 0.0));
  EXPECT_TRUE(bend.tensions_N.allFinite());
  EXPECT_LE(bend.tensions_N.maxCoeff(), 7.0);
  EXPECT_FALSE(bend.reachable);
  const TensionRequest idle = mapping.tensionsForVirtualInput(VirtualInput(0.0, 0.0, 0.0));
  EXPECT_EQ(idle.tensions_N, Eigen::Vector3d::Zero());
  EXPECT_TRUE(idle.reachable);
}

TEST(TensionMapping, VirtualInputRoundTrip) {
  const TensionMapping mapping;
  const VirtualInput u(20.0, 0.02, -0.01);
  const TensionRequest request = mapping.tensionsForVirtualInput(u);
  ASSERT_TRUE(request.reachable);
  EXPECT_LT((mapping.virtualInputFromTensions(20.0, request.tensions_N) - u).norm(), 1e-12);
}

TEST(TensionMapping, CalibratedCurvesReplaceTheLinearLaw) {
  TensionMappingParameters p;
  p.tendon_curves[1] = TendonCurvatureCurve::fromSamples({2.0, 4.0, 7.0}, {1e-3, 1.5e-3, 1.8e-3});
  const TensionMapping mapping(p);
  const Eigen::Vector2d direction = mapping.tendonDirection(1);
  const TensionRequest request = mapping.tensionsForCurvature(1.2e-3 * direction);
  ASSERT_TRUE(request.reachable);
  EXPECT_NEAR(request.tensions_N(1), 2.8, 1e-9);  // on the 2..4 N segment
  EXPECT_NEAR(request.tensions_N(0) + request.tensions_N(2), 0.0, 1e-9);
}

TEST(TendonCurvatureCurve, RejectsNonMonotoneSamples) {
  EXPECT_THROW(TendonCurvatureCurve::fromSamples({1.0, 0.5}, {1e-4, 2e-4}), std::invalid_argument);
  EXPECT_THROW(TendonCurvatureCurve::fromSamples({1.0, 2.0}, {2e-4, 1e-4}), std::invalid_argument);
  EXPECT_THROW(TendonCurvatureCurve::linear(-1.0), std::invalid_argument);
  EXPECT_THROW(TendonCurvatureCurve::linear(std::nan("")), std::invalid_argument);
}

TEST(TensionMapping, RejectsBadParameters) {
  TensionMappingParameters p;
  p.max_tension_N = 0.0;
  EXPECT_THROW(TensionMapping{p}, std::invalid_argument);
  p.max_tension_N = 7.0;
  p.tendon_angle_offset_rad = std::nan("");
  EXPECT_THROW(TensionMapping{p}, std::invalid_argument);
}

}  // namespace
}  // namespace stylet
