#include "apps/command/start_state_confirmation.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace stylet {
namespace {

TEST(StartStateConfirmation, OnlyYesStartsTheRun) {
  std::istringstream answers("yes\nyes \r\nno\n");
  std::ostringstream prompts;
  EXPECT_FALSE(confirmStartState("0001", "bench", answers, prompts));
  EXPECT_FALSE(confirmStartState("0002", "bench", answers, prompts));
  const auto third = confirmStartState("0003", "bench", answers, prompts);
  ASSERT_TRUE(third);
  EXPECT_EQ(*third, "the answer was 'no', not yes");
  const auto fourth = confirmStartState("0004", "bench", answers, prompts);
  ASSERT_TRUE(fourth);
  EXPECT_EQ(*fourth, "no answer (the input ended)");
  EXPECT_NE(prompts.str().find("run 0003 on bench: put the stylet at its start state"), std::string::npos);
}

}  // namespace
}  // namespace stylet
