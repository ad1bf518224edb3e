#include "simulation/safety_limiter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

TEST(SafetyLimiter, ClampsTensionAndSpeed) {
  const SafetyLimiter limiter(SafetyLimits{});
  Command c;
  c.virtual_input << 40.0, 0.1, 0.0;
  c.tendon_tensions_N << -1.0, 3.0, 12.0;
  const LimitedCommand limited = limiter.limit(c);
  EXPECT_TRUE(limited.clamped);
  EXPECT_DOUBLE_EQ(limited.command.insertionSpeed(), 25.0);
  EXPECT_EQ(limited.command.tendon_tensions_N, Eigen::Vector3d(0.0, 3.0, 7.0));
  c.virtual_input(0) = 10.0;
  c.tendon_tensions_N << 1.0, 2.0, 3.0;
  EXPECT_FALSE(limiter.limit(c).clamped);
}

TEST(SafetyLimiter, StopsOnBadMeasurements) {
  const SafetyLimiter limiter(SafetyLimits{});
  Measurement m;
  m.time_s = 1.0;
  EXPECT_FALSE(limiter.checkMeasurement(m, 0.95).has_value());
  EXPECT_TRUE(limiter.checkMeasurement(m, 1.0).has_value());  // stale: the clock did not advance
  m.tip_position_mm.z() = 301.0;
  EXPECT_TRUE(limiter.checkMeasurement(m, 0.95).has_value());
  m.tip_position_mm.z() = std::nan("");
  EXPECT_EQ(*limiter.checkMeasurement(m, 0.95), "plant returned a non-finite measurement");
}

TEST(SafetyLimiter, StopsOnTooLargeOrNonFiniteInsertionForceWhenMeasured) {
  SafetyLimits limits;
  limits.max_insertion_force_N = 5.0;
  const SafetyLimiter limiter(limits);
  Measurement m;
  m.time_s = 1.0;
  m.insertion_force_N = 50.0;  // not measured: no flag, no check
  EXPECT_FALSE(limiter.checkMeasurement(m, 0.95).has_value());
  m.has_insertion_force = true;
  m.insertion_force_N = 4.9;
  EXPECT_FALSE(limiter.checkMeasurement(m, 0.95).has_value());
  m.insertion_force_N = 5.1;
  const auto reason = limiter.checkMeasurement(m, 0.95);
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("insertion force 5.1"), std::string::npos) << *reason;
  m.insertion_force_N = -5.1;  // pulling back out against the tissue counts too
  EXPECT_TRUE(limiter.checkMeasurement(m, 0.95).has_value());
  m.insertion_force_N = std::nan("");
  EXPECT_EQ(*limiter.checkMeasurement(m, 0.95), "plant returned a non-finite measurement");
  limits.max_insertion_force_N = 0.0;
  EXPECT_THROW(SafetyLimiter{limits}, std::invalid_argument);
}

TEST(SafetyLimiter, StopsOnNonFiniteOrLateCommands) {
  SafetyLimits limits;
  limits.controller_deadline_s = 0.05;
  const SafetyLimiter limiter(limits);
  Command c;
  EXPECT_FALSE(limiter.checkCommand(c, 0.01).has_value());
  EXPECT_TRUE(limiter.checkCommand(c, 0.06).has_value());
  c.tendon_tensions_N(1) = std::nan("");
  EXPECT_TRUE(limiter.checkCommand(c, 0.0).has_value());
}

TEST(SafetyLimiter, RejectsInconsistentLimits) {
  SafetyLimits limits;
  limits.min_insertion_speed_mm_per_s = 30.0;
  EXPECT_THROW(SafetyLimiter{limits}, std::invalid_argument);
}

}  // namespace
}  // namespace stylet
