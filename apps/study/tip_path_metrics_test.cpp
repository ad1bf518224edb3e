#include "apps/study/tip_path_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

// n points of an arc of radius R [mm] in the y-z plane from the origin along +z, bending toward +y.
std::vector<Eigen::Vector3d> arc(double radius_mm, double length_mm, int n) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double s = length_mm * i / (n - 1), angle = s / radius_mm;
    points.emplace_back(0.0, radius_mm * (1.0 - std::cos(angle)), radius_mm * std::sin(angle));
  }
  return points;
}

TEST(TipPathMetrics, ThreePointCurvatureIsTheCircleThroughThem) {
  const double r = 50.0;
  EXPECT_NEAR(*threePointCurvature({r, 0, 0}, {0, r, 0}, {-r, 0, 0}), 1.0 / r, 1e-12);
  EXPECT_EQ(*threePointCurvature({0, 0, 0}, {0, 0, 1}, {0, 0, 3}), 0.0);
  EXPECT_FALSE(threePointCurvature({0, 0, 1}, {0, 0, 1}, {0, 0, 3}));
}

TEST(TipPathMetrics, AConstantCurvaturePathHasRatioOneAndNoResidual) {
  std::vector<Eigen::Vector3d> path(5, Eigen::Vector3d::Zero());  // at rest before the insertion
  for (const auto& p : arc(400.0, 150.0, 151)) path.push_back(p);
  const TipPathMetrics m = tipPathMetrics(path);
  ASSERT_TRUE(m.circle_curvature_per_mm && m.curvature_ratio_halves);
  EXPECT_NEAR(*m.circle_curvature_per_mm, 1.0 / 400.0, 1e-9);
  EXPECT_NEAR(*m.circle_rms_mm, 0.0, 1e-9);
  EXPECT_NEAR(*m.first_half_curvature_per_mm, 1.0 / 400.0, 1e-9);
  EXPECT_NEAR(*m.second_half_curvature_per_mm, 1.0 / 400.0, 1e-9);
  EXPECT_NEAR(*m.curvature_ratio_halves, 1.0, 1e-6);
  EXPECT_EQ(m.byName("curvature_ratio_halves"), m.curvature_ratio_halves);
  EXPECT_FALSE(m.byName("no_such_metric"));
}

TEST(TipPathMetrics, ACurvatureThatGrowsAlongThePathShowsInTheRatioAndTheResidual) {
  // Curvature growing linearly with arc length (a clothoid), integrated in small steps.
  std::vector<Eigen::Vector3d> path = {Eigen::Vector3d::Zero()};
  double heading = 0.0;
  const double ds = 0.5, growth = 2e-6;  // kappa = growth * s [1/mm]
  for (int i = 1; i <= 300; ++i) {
    heading += growth * (i - 0.5) * ds * ds;
    path.push_back(path.back() + ds * Eigen::Vector3d(0.0, std::sin(heading), std::cos(heading)));
  }
  const TipPathMetrics m = tipPathMetrics(path);
  ASSERT_TRUE(m.curvature_ratio_halves);
  // Mean curvature over the second half (s in [75, 150]) over the first's ([0, 75]): 3.
  EXPECT_NEAR(*m.curvature_ratio_halves, 3.0, 0.15);
  EXPECT_GT(*m.circle_rms_mm, 0.01);
}

TEST(TipPathMetrics, APathTooShortLeavesEveryMetricEmpty) {
  const TipPathMetrics m = tipPathMetrics({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {0, 0, 1}});
  for (const std::string& name : tipPathMetricNames()) EXPECT_FALSE(m.byName(name)) << name;
  EXPECT_TRUE(isTipPathMetric("tip_path.circle_rms_mm"));
  EXPECT_FALSE(isTipPathMetric("final_error_mm"));
}

}  // namespace
}  // namespace stylet
