#include "simulation/multibody/tissue_channel.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

TEST(TissueChannel, PreCutChannelIsStraightFromTheSurface) {
  const TissueChannel channel(Eigen::Vector3d(0, 0, -40), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(channel.lengthMm(), 40.0);
  const auto projection = channel.project(Eigen::Vector3d(1, -2, -10), 30.0, 5.0);
  EXPECT_NEAR((projection.point_mm - Eigen::Vector3d(0, 0, -10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((projection.tangent - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(TissueChannel, PointOnAStraightChannelProjectsOntoItself) {
  TissueChannel channel(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int i = 1; i <= 100; ++i) channel.append(Eigen::Vector3d(0.1 * i, 0, i));
  const Eigen::Vector3d on_channel(5.05, 0, 50.5);
  const auto projection = channel.project(on_channel, 50.7, 3.0);
  EXPECT_NEAR((projection.point_mm - on_channel).norm(), 0.0, 1e-12);
}

TEST(TissueChannel, AppendIgnoresPointsThatDoNotAdvance) {
  TissueChannel channel(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1));
  channel.append(Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(channel.points().size(), 2u);
  EXPECT_DOUBLE_EQ(channel.lengthMm(), 1.0);
}

TEST(TissueChannel, ProjectionFindsTheNearestSegmentOfACurve) {
  TissueChannel channel(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double radius = 100.0;
  for (int i = 1; i <= 200; ++i) {
    const double angle = 0.005 * i;
    channel.append(Eigen::Vector3d(radius * (1 - std::cos(angle)), 0, radius * std::sin(angle)));
  }
  // A point 0.5 mm outside the arc at angle 0.5 rad projects back along the radius.
  const Eigen::Vector3d on_arc(radius * (1 - std::cos(0.5)), 0, radius * std::sin(0.5));
  const Eigen::Vector3d outward(-std::cos(0.5), 0, std::sin(0.5));
  const auto projection = channel.project(on_arc + 0.5 * outward, 50.0, 5.0);
  EXPECT_NEAR((projection.point_mm - on_arc).norm(), 0.0, 1e-3);
  // A guess of the arc off by 4 mm either way, within the window, finds the same point.
  for (const double guess : {46.0, 54.0}) {
    EXPECT_NEAR((channel.project(on_arc + 0.5 * outward, guess, 5.0).point_mm - on_arc).norm(), 0.0, 1e-3)
        << guess;
  }
}

}  // namespace
}  // namespace stylet
