#include "apps/study/factor_distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace stylet {
namespace {

FactorDistribution between(DistributionKind kind, double low = 0, double high = 1) {
  FactorDistribution d;
  d.kind = kind;
  d.low = low;
  d.high = high;
  return d;
}

TEST(StandardNormal, QuantileInvertsTheCdfFromTheTailsToTheMiddle) {
  for (double p : {1e-300, 1e-310, 1e-20, 1e-8, 0.001, 0.025, 0.2, 0.5, 0.7, 0.975, 0.999, 1.0 - 1e-12}) {
    const double x = standardNormalQuantile(p);
    EXPECT_NEAR(standardNormalCdf(x) / p, 1.0, 1e-12) << p;
  }
  EXPECT_NEAR(standardNormalQuantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(standardNormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_THROW(standardNormalQuantile(0.0), std::domain_error);
  EXPECT_THROW(standardNormalQuantile(1.0), std::domain_error);
}

TEST(FactorDistribution, QuantilesOfEachKind) {
  FactorDistribution uniform = between(DistributionKind::uniform, 2, 6);
  EXPECT_DOUBLE_EQ(uniform.quantile(0.25), 3.0);
  FactorDistribution log_uniform = between(DistributionKind::log_uniform, 0.01, 1);
  EXPECT_NEAR(log_uniform.quantile(0.5), 0.1, 1e-15);
  FactorDistribution normal = between(DistributionKind::normal);
  normal.mean = 10, normal.standard_deviation = 2;
  EXPECT_NEAR(normal.quantile(0.975), 10 + 2 * 1.959963984540054, 1e-12);
  FactorDistribution truncated = between(DistributionKind::truncated_normal, 9, 100);
  truncated.mean = 10, truncated.standard_deviation = 2;
  // Half the mass above 9 lies above the median of the truncated law; every quantile stays inside.
  const double median = truncated.quantile(0.5);
  EXPECT_NEAR(
      (standardNormalCdf((median - 10) / 2) - standardNormalCdf(-0.5)) / (1 - standardNormalCdf(-0.5)), 0.5,
      1e-12);
  EXPECT_GE(truncated.quantile(1e-12), 9.0);
  FactorDistribution choice = between(DistributionKind::choice);
  choice.choices = {"a", "b", "c"};
  EXPECT_EQ(choice.valueText(0.01), "a");
  EXPECT_EQ(choice.valueText(0.5), "b");
  EXPECT_EQ(choice.valueText(0.99), "c");
}

TEST(FactorDistribution, InvalidParametersAreNamed) {
  EXPECT_NE(between(DistributionKind::uniform, 1, 1).problem(), "");
  EXPECT_NE(between(DistributionKind::log_uniform, 0, 1).problem(), "");
  FactorDistribution normal = between(DistributionKind::normal);
  normal.standard_deviation = 0;
  EXPECT_NE(normal.problem(), "");
  FactorDistribution far = between(DistributionKind::truncated_normal, 100, 101);
  EXPECT_NE(far.problem().find("no probability"), std::string::npos);
  EXPECT_NE(between(DistributionKind::choice).problem(), "");
  EXPECT_EQ(between(DistributionKind::uniform, 0, 1).problem(), "");
}

TEST(RoundTripText, ReadsBackAsTheSameDouble) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 123456789.123, -2.5}) EXPECT_EQ(std::stod(roundTripText(v)), v);
  EXPECT_EQ(roundTripText(0.25), "0.25");
}

}  // namespace
}  // namespace stylet
