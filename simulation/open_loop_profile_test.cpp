#include "simulation/open_loop_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

OpenLoopProfile stepProfile() { return OpenLoopProfile({{0.0, 20.0, {5, 0, 0}}, {5.0, 10.0, {0, 6, 0}}}); }

TEST(OpenLoopProfile, HoldsEachRowUntilTheNext) {
  const OpenLoopProfile profile = stepProfile();
  EXPECT_EQ(profile.commandAt(0.0).tendon_tensions_N, Eigen::Vector3d(5, 0, 0));
  EXPECT_EQ(profile.commandAt(4.99).insertionSpeed(), 20.0);
  // Sampled exactly at a row's time (as a 0.05 s loop reaches 5 s), the new row applies.
  EXPECT_EQ(profile.commandAt(100 * 0.05).tendon_tensions_N, Eigen::Vector3d(0, 6, 0));
  EXPECT_EQ(profile.commandAt(1e6).insertionSpeed(), 10.0);
  EXPECT_EQ(profile.commandAt(3.0).virtual_input.tail<2>(), Eigen::Vector2d::Zero());
}

TEST(OpenLoopProfile, RejectsRowsThatCannotBePlayed) {
  EXPECT_THROW(OpenLoopProfile({}), std::invalid_argument);
  EXPECT_THROW(OpenLoopProfile({{1.0, 20.0, {0, 0, 0}}}), std::invalid_argument);  // not at 0 s
  EXPECT_THROW(OpenLoopProfile({{0.0, 20.0, {0, 0, 0}}, {0.0, 1.0, {0, 0, 0}}}), std::invalid_argument);
  EXPECT_THROW(OpenLoopProfile({{0.0, 20.0, {-1, 0, 0}}}), std::invalid_argument);  // pushes
  EXPECT_THROW(OpenLoopProfile({{0.0, std::nan(""), {0, 0, 0}}}), std::invalid_argument);
}

TEST(OpenLoopController, PlaysTheProfileOnTheRunsClockNotTheDevicesClock) {
  OpenLoopController controller(stepProfile(), 2.0);
  controller.reset();
  // A device that powered up long ago: its clock says 1000 s at the run's first step.
  Measurement m;
  m.time_s = 1000.0;
  ControllerReport report;
  const Eigen::Matrix3Xd no_reference = Eigen::Matrix3Xd::Zero(3, 1);
  std::vector<Eigen::Vector3d> played;
  for (int k = 0; k < 4; ++k, m.time_s += 2.0)
    played.push_back(controller.update(m, no_reference, report).tendon_tensions_N);
  EXPECT_EQ(report.status_name, "open_loop");
  // Run times 0, 2, 4, 6 s.
  for (int k = 0; k < 4; ++k) EXPECT_EQ(played[k], stepProfile().commandAt(2.0 * k).tendon_tensions_N) << k;
  EXPECT_EQ(played[3], Eigen::Vector3d(0, 6, 0));
  // A new run starts the profile again.
  controller.reset();
  EXPECT_EQ(controller.update(m, no_reference, report).tendon_tensions_N,
            stepProfile().commandAt(0.0).tendon_tensions_N);
}

}  // namespace
}  // namespace stylet
