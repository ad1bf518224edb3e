#include "apps/study/study_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stylet {

double sortedQuantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw std::invalid_argument("sortedQuantile: no values");
  const double position = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

MetricStatistics metricStatistics(std::vector<double> values) {
  MetricStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standard_deviation =
      values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  s.minimum = values.front();
  s.maximum = values.back();
  s.p05 = sortedQuantile(values, 0.05);
  s.median = sortedQuantile(values, 0.5);
  s.p95 = sortedQuantile(values, 0.95);
  return s;
}

RateInterval wilsonInterval(std::uint64_t successes, std::uint64_t trials, double z) {
  if (trials == 0 || successes > trials)
    throw std::invalid_argument("wilsonInterval: needs 0 <= k <= n, n > 0");
  const double n = static_cast<double>(trials), p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace stylet
