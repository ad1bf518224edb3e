#include "simulation/safety_supervisor.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

Measurement at(double time_s, std::uint64_t sequence, Eigen::Vector3d tip = {0.0, 0.0, 50.0}) {
  Measurement m;
  m.time_s = time_s;
  m.sequence = sequence;
  m.tip_position_mm = tip;
  return m;
}

Command tensions(double t1, double t2, double t3) {
  Command c;
  c.tendon_tensions_N = {t1, t2, t3};
  return c;
}

TEST(SafetySupervisor, LimitsTheTensionsRateOfChangeBetweenCommands) {
  SafetyLimits limits;
  limits.max_tension_rate_N_per_s = 20.0;
  SafetySupervisor safety(limits);
  LimitedCommand first = safety.limit(tensions(5, 0, 0), 0.05);
  EXPECT_FALSE(first.clamped);  // nothing sent yet: only the range applies
  safety.noteSent(tensions(0, 3, 0));
  const LimitedCommand next = safety.limit(tensions(5, 0, 6.5), 0.05);  // 1 N per 50 ms at most
  EXPECT_TRUE(next.clamped);
  EXPECT_NEAR(next.command.tendon_tensions_N(0), 1.0, 1e-12);
  EXPECT_NEAR(next.command.tendon_tensions_N(1), 2.0, 1e-12);
  EXPECT_NEAR(next.command.tendon_tensions_N(2), 1.0, 1e-12);
}

TEST(SafetySupervisor, StopsOnMeasurementsThatDoNotMoveForward) {
  SafetySupervisor safety(SafetyLimits{});
  EXPECT_FALSE(safety.checkMeasurement(at(0.00, 1)));
  EXPECT_FALSE(safety.checkMeasurement(at(0.05, 2)));
  const auto repeated = safety.checkMeasurement(at(0.05, 3));
  ASSERT_TRUE(repeated);
  EXPECT_NE(repeated->find("stale measurement"), std::string::npos);
  SafetySupervisor other(SafetyLimits{});
  other.checkMeasurement(at(0.0, 5));
  const auto backwards = other.checkMeasurement(at(0.05, 4));
  ASSERT_TRUE(backwards);
  EXPECT_NE(backwards->find("non-monotonic measurement: sequence 4 after 5"), std::string::npos);
}

TEST(SafetySupervisor, StopsWhenTheTipLeavesTheWorkspaceBox) {
  SafetyLimits limits;
  limits.workspace_min_mm = {-20, -20, -5};
  limits.workspace_max_mm = {20, 20, 250};
  SafetySupervisor safety(limits);
  EXPECT_FALSE(safety.checkMeasurement(at(0.0, 1, {19, -19, 100})));
  const auto outside = safety.checkMeasurement(at(0.05, 2, {0, -21, 100}));
  ASSERT_TRUE(outside);
  EXPECT_NE(outside->find("left the workspace box"), std::string::npos) << *outside;
}

TEST(SafetySupervisor, StopsWhenMeasuredTensionsDisagreeWithTheCommandForTooLong) {
  SafetyLimits limits;
  limits.tension_tolerance_N = 0.5;
  limits.tension_disagreement_s = 0.2;
  SafetySupervisor safety(limits);
  safety.noteSent(tensions(4, 0, 0));
  Measurement m = at(0.0, 1);
  m.has_tendon_tensions = true;
  m.tendon_tensions_N = {2.0, 0.0, 0.0};  // still rising: a lag, not yet a fault
  EXPECT_FALSE(safety.checkMeasurement(m));
  m = at(0.1, 2);
  m.has_tendon_tensions = true;
  m.tendon_tensions_N = {3.8, 0.0, 0.0};  // within tolerance: the timer restarts
  EXPECT_FALSE(safety.checkMeasurement(m));
  for (int i = 0; i < 4; ++i) {
    m = at(0.15 + 0.05 * i, 3 + i);
    m.has_tendon_tensions = true;
    m.tendon_tensions_N = {1.0, 0.0, 0.0};  // a stuck load cell
    EXPECT_FALSE(safety.checkMeasurement(m)) << i;
  }
  m = at(0.36, 7);
  m.has_tendon_tensions = true;
  m.tendon_tensions_N = {1.0, 0.0, 0.0};
  const auto why = safety.checkMeasurement(m);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("disagree with the commanded"), std::string::npos) << *why;
}

// A device's clock counts microseconds: 370526 us less 120526 us is 0.25 s, though the two times converted
// to seconds differ by 0.24999999999999997. The disagreement has lasted 0.25 s, and the stop comes now, not a
// period later.
TEST(SafetySupervisor, ADisagreementOfExactlyItsDurationOnAMicrosecondClockStops) {
  SafetyLimits limits;
  limits.tension_disagreement_s = 0.25;
  SafetySupervisor safety(limits);
  safety.noteSent(tensions(4, 0, 0));
  Measurement m = at(1e-6 * 120526.0, 1);
  m.has_tendon_tensions = true;
  m.tendon_tensions_N = {0.0, 0.0, 0.0};
  EXPECT_FALSE(safety.checkMeasurement(m));
  m = at(1e-6 * 370526.0, 2);
  m.has_tendon_tensions = true;
  m.tendon_tensions_N = {0.0, 0.0, 0.0};
  ASSERT_LT(m.time_s - 1e-6 * 120526.0, 0.25);  // the rounding this is about
  const auto why = safety.checkMeasurement(m);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("disagree with the commanded"), std::string::npos) << *why;
}

TEST(SafetySupervisor, TheDevicesLowerLimitsApply) {
  SafetyLimits limits;  // 7 N, 25 mm/s, -5 mm/s, 300 mm
  SafetySupervisor safety(limits);
  const std::string changed = safety.tighten({5.0, 30.0, -2.0, 280.0});
  EXPECT_NE(changed.find("max_tension_N 7 -> 5"), std::string::npos) << changed;
  EXPECT_NE(changed.find("min_insertion_speed_mm_per_s -5 -> -2"), std::string::npos) << changed;
  EXPECT_EQ(changed.find("max_insertion_speed"), std::string::npos) << changed;  // the host's is lower
  EXPECT_DOUBLE_EQ(safety.limits().max_tension_N, 5.0);
  EXPECT_DOUBLE_EQ(safety.limits().max_depth_mm, 280.0);
  Command fast = tensions(6, 6, 6);
  fast.virtual_input(0) = -4.0;
  const LimitedCommand limited = safety.limit(fast, 0.05);
  EXPECT_DOUBLE_EQ(limited.command.tendon_tensions_N(0), 5.0);
  EXPECT_DOUBLE_EQ(limited.command.insertionSpeed(), -2.0);
}

}  // namespace
}  // namespace stylet
