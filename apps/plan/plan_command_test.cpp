#include "apps/plan/plan_command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace stylet {
namespace {

std::string problem(int segments, double speed, double buffer, double max_speed = 20.0) {
  PlanOptions o;
  o.segments = segments;
  o.speed_mm_per_s = speed;
  o.buffer_mm = buffer;
  return planOptionsProblem(o, max_speed);
}

TEST(PlanOptions, EachOptionIsRefusedOutsideItsRangeAndNaNOutsideEvery) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  EXPECT_EQ(problem(4, 10, 0.5), "");
  EXPECT_EQ(problem(1, 0.1, 0), "");
  EXPECT_EQ(problem(64, 20, 100), "");
  EXPECT_NE(problem(0, 10, 0.5).find("--segments"), std::string::npos);
  EXPECT_NE(problem(65, 10, 0.5).find("--segments"), std::string::npos);
  for (double speed : {0.0, 0.09, 20.5, inf, -inf, nan})
    EXPECT_NE(problem(4, speed, 0.5).find("--speed"), std::string::npos) << speed;
  // A limit that is itself infinite does not let an infinite speed through (found by the plan fuzzer).
  EXPECT_NE(problem(4, inf, 0.5, inf).find("--speed"), std::string::npos);
  for (double buffer : {-1e-9, -1e9, 100.5, inf, nan})
    EXPECT_NE(problem(4, 10, buffer).find("--buffer"), std::string::npos) << buffer;
}

}  // namespace
}  // namespace stylet
