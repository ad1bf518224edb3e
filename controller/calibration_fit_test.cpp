#include "controller/calibration_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace stylet {
namespace {

std::vector<Eigen::Vector3d> arc(double radius, double length, int count, const Eigen::Vector3d& plane_axis) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const double angle = length / radius * i / (count - 1);
    points.push_back(radius * (1 - std::cos(angle)) * plane_axis +
                     radius * std::sin(angle) * Eigen::Vector3d::UnitZ());
  }
  return points;
}

TEST(CalibrationFit, CircleFitRecoversTheCurvatureOfAnArcInAnyPlane) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  const CircleFit fit = fitCircleInPlane(arc(400.0, 150.0, 31, axis));
  EXPECT_NEAR(fit.curvature_per_mm, 1.0 / 400.0, 1e-9);
  EXPECT_LT(fit.rms_residual_mm, 1e-9);
  EXPECT_NEAR(std::abs(fit.plane_normal.dot(axis)), 0.0, 1e-9);
}

TEST(CalibrationFit, CircleFitIsUnbiasedUnderNoise) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  auto points = arc(500.0, 150.0, 61, Eigen::Vector3d::UnitY());
  for (auto& p : points) p += Eigen::Vector3d(noise(random), noise(random), noise(random));
  EXPECT_NEAR(fitCircleInPlane(points).curvature_per_mm, 1.0 / 500.0, 0.05 / 500.0);
}

TEST(CalibrationFit, StraightPathHasZeroCurvature) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.push_back(Eigen::Vector3d(0, 0, 10.0 * i));
  EXPECT_EQ(fitCircleInPlane(line).curvature_per_mm, 0.0);
  EXPECT_THROW(fitCircleInPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}), std::invalid_argument);
}

TEST(CalibrationFit, ProportionalFitHasZeroOffsetAndReportsQuality) {
  const ProportionalFit exact = fitProportional({1, 2, 3}, {2, 4, 6});
  EXPECT_DOUBLE_EQ(exact.slope, 2.0);
  EXPECT_DOUBLE_EQ(exact.r_squared, 1.0);
  // y = 1 + x has an offset the zero-intercept fit cannot take: it shows in the residuals and R^2.
  const ProportionalFit offset = fitProportional({1, 2, 3, 4}, {2, 3, 4, 5});
  EXPECT_NEAR(offset.slope, 40.0 / 30.0, 1e-12);
  EXPECT_LT(offset.r_squared, 0.9);
  EXPECT_EQ(offset.residuals.size(), 4u);
  EXPECT_THROW(fitProportional({0, 0}, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
