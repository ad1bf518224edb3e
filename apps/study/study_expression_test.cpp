#include "apps/study/study_expression.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

double value(const std::string& text, const std::vector<double>& values = {}) {
  return StudyExpression(text, {"a", "depth_mm"})
      .evaluate(values.empty() ? std::vector<double>{2, 100} : values);
}

std::string refusal(const std::string& text) {
  try {
    StudyExpression(text, {"a", "depth_mm"});
  } catch (const StudyExpressionError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyExpression, PrecedenceAssociativityFunctionsAndVariables) {
  EXPECT_DOUBLE_EQ(value("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(value("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(value("8 / 4 / 2"), 1);    // left associative
  EXPECT_DOUBLE_EQ(value("2 ^ 3 ^ 2"), 512);  // right associative
  EXPECT_DOUBLE_EQ(value("-2 ^ 2"), -4);      // the power binds tighter than the sign
  EXPECT_DOUBLE_EQ(value("a * depth_mm - 1e2"), 100);
  EXPECT_DOUBLE_EQ(value("sqrt(a * 8) + max(a, 3) + atan2(0, -1)"), 4 + 3 + std::acos(-1.0));
  EXPECT_DOUBLE_EQ(value("a", {5, 0}), 5);
  EXPECT_DOUBLE_EQ(value("round(1000 * 2 / 3) / 1000 + floor(-0.5) + ceil(0.2)"), 0.667 - 1 + 1);
  // The asymmetry study's lateral offset of the arc through the depth at curvature k: (1 - sqrt(1 - k^2 z^2))
  // / k.
  const double k = 0.5 * 7 * 2.6e-4;
  EXPECT_NEAR(value("(1 - sqrt(1 - (a * depth_mm)^2)) / a", {k, 120}), (1 - std::sqrt(1 - k * k * 14400)) / k,
              1e-12);
  EXPECT_TRUE(std::isnan(value("sqrt(0 - a)")));
  EXPECT_TRUE(std::isinf(value("1 / (a - 2)")));
}

TEST(StudyExpression, SyntaxErrorsNameTheCharacterAndWhatWasExpected) {
  EXPECT_NE(refusal("a + dpeth")
                .find("at character 5 of 'a + dpeth': unknown name 'dpeth' (the study's variables: a, "
                      "depth_mm)"),
            std::string::npos)
      << refusal("a + dpeth");
  EXPECT_NE(refusal("sqr(a)").find("unknown function 'sqr'"), std::string::npos);
  EXPECT_NE(refusal("(a + 1").find("expected ')'"), std::string::npos);
  EXPECT_NE(refusal("a +").find("expected a number, a name or '('"), std::string::npos);
  EXPECT_NE(refusal("a 2").find("expected an operator or the end"), std::string::npos);
  EXPECT_NE(refusal("max(a)").find("max takes 2 argument(s)"), std::string::npos);
  EXPECT_NE(refusal("a # 2").find("expected an operator or the end"), std::string::npos);
}

TEST(StudyExpression, ADeepExpressionIsRefusedNotAStackOverflow) {
  const auto repeated = [](const std::string& part, int n) {
    std::string text;
    for (int i = 0; i < n; ++i) text += part;
    return text;
  };
  // Each shape of depth: parentheses, signs, powers, function calls and a long chain of one operator.
  for (const std::string& deep :
       {repeated("(", 100000) + "1" + repeated(")", 100000), repeated("-", 100000) + "1",
        "2" + repeated("^2", 3000), repeated("abs(", 3000) + "a" + repeated(")", 3000),
        "1" + repeated("+1", 2000)}) {
    const std::string why = refusal(deep);
    EXPECT_TRUE(why.find("nested deeper than 64") != std::string::npos ||
                why.find("longer than 4096 characters") != std::string::npos)
        << why.substr(0, 200);
    EXPECT_LT(why.size(), 300u);  // the message shows the start of the text, not all of it
  }
  EXPECT_DOUBLE_EQ(value(repeated("(", 60) + "a" + repeated(")", 60)), 2);
  EXPECT_DOUBLE_EQ(value("1" + repeated("+1", 60)), 61);
}

}  // namespace
}  // namespace stylet
