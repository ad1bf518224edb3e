#include "apps/study/study_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

TEST(StudyStatistics, MeanSpreadAndType7Quantiles) {
  const MetricStatistics s = metricStatistics({4, 1, 3, 2, 5});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.minimum, 1.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p05, 1.2);  // numpy.quantile([1, 2, 3, 4, 5], 0.05)
  EXPECT_DOUBLE_EQ(s.p95, 4.8);
  EXPECT_DOUBLE_EQ(s.maximum, 5.0);
  EXPECT_EQ(metricStatistics({}).count, 0u);
  EXPECT_DOUBLE_EQ(metricStatistics({7}).standard_deviation, 0.0);
}

TEST(StudyStatistics, WilsonIntervalMatchesTheClosedFormAndStaysInsideZeroOne) {
  // 8 of 10: the textbook values (0.4902, 0.9433) at 95 %.
  const RateInterval r = wilsonInterval(8, 10);
  EXPECT_DOUBLE_EQ(r.rate, 0.8);
  EXPECT_NEAR(r.low, 0.4902, 5e-5);
  EXPECT_NEAR(r.high, 0.9433, 5e-5);
  const RateInterval all = wilsonInterval(20, 20);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 0.8389, 5e-5);
  const RateInterval none = wilsonInterval(0, 20);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_GT(none.high, 0.1);
  EXPECT_THROW(wilsonInterval(3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
