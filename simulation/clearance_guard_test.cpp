#include "simulation/clearance_guard.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

std::shared_ptr<const AnatomyScene> ballAhead() {
  OrganShape ball;
  ball.center_mm = {0, 0, 50};
  ball.radius_mm = 10;
  std::vector<OrganAtRisk> organs{makeOrganAtRisk("bladder", ball, 3.0)};
  return std::make_shared<const AnatomyScene>(std::move(organs), 0.5);
}

Command insertAt(double speed_mm_per_s) {
  Command c;
  c.virtual_input(0) = speed_mm_per_s;
  return c;
}

TEST(ClearanceGuard, ACommandThatWouldCrossTheMarginWithinThePeriodIsRefusedNamingTheOrgan) {
  const ClearanceGuard guard(ballAhead());
  Measurement m;
  m.tip_position_mm = {0, 0, 35.0};  // 15 mm from the centre: 5 - 0.5 = 4.5 mm clear, margin 3
  m.tip_direction = {0, 0, 1};
  EXPECT_FALSE(guard.refusal(m, insertAt(20), 0.05));         // 1 mm on: 3.5 mm clear
  const auto refused = guard.refusal(m, insertAt(40), 0.05);  // 2 mm on: 2.5 mm clear
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->find("bladder's margin of 3.000 mm"), std::string::npos) << *refused;
  EXPECT_NE(refused->find("2.500 mm"), std::string::npos) << *refused;
}

TEST(ClearanceGuard, PassingBesideAnOrganOrLeavingByTheChannelIsAllowed) {
  const ClearanceGuard guard(ballAhead());
  Measurement m;
  m.tip_position_mm = {0, 0, 37.0};  // already within the margin (2.5 mm clear)
  m.tip_direction = {0, 0, 1};
  EXPECT_FALSE(guard.refusal(m, insertAt(-5), 0.05));  // retracting
  EXPECT_FALSE(guard.refusal(m, insertAt(0), 0.05));
  EXPECT_TRUE(guard.refusal(m, insertAt(1), 0.05));
  m.tip_position_mm = {20, 0, 45.0};  // beside it, heading past
  EXPECT_FALSE(guard.refusal(m, insertAt(24), 0.05));
  EXPECT_FALSE(ClearanceGuard(nullptr).refusal(m, insertAt(24), 0.05));
}

}  // namespace
}  // namespace stylet
