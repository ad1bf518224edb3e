#include "hardware/fault_plan.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

TEST(FaultPlan, ParsesKindTimeDurationAndValue) {
  std::mt19937_64 random(1);
  FaultEvent f = parseFault("corrupt_bytes@2.5+0.5:0.02", random);
  EXPECT_EQ(f.kind, FaultKind::corrupt_bytes);
  EXPECT_DOUBLE_EQ(f.at_s, 2.5);
  EXPECT_DOUBLE_EQ(f.duration_s, 0.5);
  EXPECT_DOUBLE_EQ(f.value, 0.02);
  EXPECT_FALSE(f.activeAt(2.4));
  EXPECT_TRUE(f.activeAt(2.9));
  EXPECT_FALSE(f.activeAt(3.0));
  f = parseFault("link_drop@3", random);
  EXPECT_LT(f.duration_s, 0.0);
  EXPECT_TRUE(f.activeAt(1e9));
  EXPECT_DOUBLE_EQ(parseFault("tension_overshoot@1", random).value, 1.5);
  EXPECT_DOUBLE_EQ(parseFault("tension_stuck@1:3", random).value, 3.0);
}

TEST(FaultPlan, RandomTimesComeFromTheSeed) {
  std::mt19937_64 a(7), b(7), c(8);
  const double t = parseFault("motor_stall@random", a, 1.0, 8.0).at_s;
  EXPECT_GE(t, 1.0);
  EXPECT_LT(t, 8.0);
  EXPECT_DOUBLE_EQ(parseFault("motor_stall@random", b, 1.0, 8.0).at_s, t);
  EXPECT_NE(parseFault("motor_stall@random", c, 1.0, 8.0).at_s, t);
}

TEST(FaultPlan, BadTextIsRefusedWithTheReason) {
  std::mt19937_64 random(1);
  const auto reason = [&](const std::string& text) {
    try {
      parseFault(text, random);
    } catch (const FaultSpecError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(reason("link_drop").find("expected KIND@TIME"), std::string::npos);
  EXPECT_NE(reason("melt@1").find("unknown kind 'melt'"), std::string::npos);
  EXPECT_NE(reason("die@soon").find("time 'soon' is not a number"), std::string::npos);
  EXPECT_NE(reason("die@-1").find("time must be >= 0"), std::string::npos);
  EXPECT_NE(reason("die@1:2").find("takes no value"), std::string::npos);
  EXPECT_NE(reason("tension_stuck@1:4").find("value must lie in"), std::string::npos);
  EXPECT_NE(reason("tension_stuck@1:1.5").find("tendon is 1, 2 or 3"), std::string::npos);
  EXPECT_NE(reason("link_drop@1+0").find("duration must be above 0"), std::string::npos);
}

}  // namespace
}  // namespace stylet
