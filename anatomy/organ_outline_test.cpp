#include "anatomy/organ_outline.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace stylet {
namespace {

TEST(OrganOutline, ASpheresProjectionIsItsCircleAndTheMarginsTheLargerOne) {
  const auto sphere = makeSphereOrgan({3.0, -4.0, 50.0}, 10.0);
  const DrawingPlane zx;  // u = z, v = x: seen along y
  for (const double offset : {0.0, 2.0}) {
    const auto lines = projectedOutline(*sphere, zx, offset);
    ASSERT_EQ(lines.size(), 1u);
    for (const Eigen::Vector2d& p : lines.front())
      EXPECT_NEAR(std::hypot(p.x() - 50.0, p.y() - 3.0), 10.0 + std::max(offset, 0.01), 0.05);
  }
}

TEST(OrganOutline, AnEllipsoidSeenAlongOneAxisShowsTheOtherTwo) {
  const auto ellipsoid = makeEllipsoidOrgan({0.0, 0.0, 40.0}, Eigen::Matrix3d::Identity(), {12.0, 6.0, 20.0});
  const DrawingPlane zy{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};  // seen along -x
  const auto lines = projectedOutline(*ellipsoid, zy, 0.0);
  ASSERT_EQ(lines.size(), 1u);
  for (const Eigen::Vector2d& p : lines.front()) {
    const double z = (p.x() - 40.0) / 20.0, y = p.y() / 6.0;
    EXPECT_NEAR(std::hypot(z, y), 1.0, 0.01);
  }
}

TEST(OrganOutline, ACapsulesCrossSectionAcrossItsAxisIsACircle) {
  const auto capsule = makeCapsuleOrgan({0.0, 0.0, 0.0}, {0.0, 0.0, 60.0}, 5.0);
  const DrawingPlane xy{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  const auto rings = crossSection(*capsule, xy, {0.0, 0.0, 25.0});
  ASSERT_EQ(rings.size(), 1u);
  for (const Eigen::Vector3d& p : rings.front()) {
    EXPECT_NEAR(p.z(), 25.0, 1e-9);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 5.0, 0.05);
  }
  EXPECT_TRUE(crossSection(*capsule, xy, {0.0, 0.0, 70.0}).empty());  // a plane beyond its end
}

}  // namespace
}  // namespace stylet
