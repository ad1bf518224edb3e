#pragma once
/// @file
/// The statistics a study report gives: location and spread of a metric over runs, its quantiles, and a
/// success rate with its Wilson score interval (which, unlike the normal approximation, stays inside [0, 1]
/// and is sound at 0 or N successes out of N).

#include <cstdint>
#include <vector>

namespace stylet {

struct MetricStatistics {
  std::size_t count = 0;                    ///< runs with a number for the metric
  double mean = 0, standard_deviation = 0;  ///< sample standard deviation (n - 1); 0 for one run
  double minimum = 0, p05 = 0, median = 0, p95 = 0, maximum = 0;
};

/// Of `values` (any order; empty gives count 0). Quantiles interpolate linearly between order statistics
/// (Hyndman and Fan's type 7, the default of R and NumPy).
MetricStatistics metricStatistics(std::vector<double> values);

/// The q-quantile (0 <= q <= 1) of sorted values by the same rule.
double sortedQuantile(const std::vector<double>& sorted, double q);

struct RateInterval {
  double rate = 0, low = 0, high = 0;
};

/// k successes of n (n > 0), with the Wilson score interval at `z` standard errors (1.96: 95 %).
RateInterval wilsonInterval(std::uint64_t successes, std::uint64_t trials, double z = 1.959963984540054);

}  // namespace stylet
