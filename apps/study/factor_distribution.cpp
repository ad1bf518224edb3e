#include "apps/study/factor_distribution.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stylet {

double standardNormalCdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double standardNormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::domain_error("standardNormalQuantile: p must lie in (0, 1)");
  // A starting point from the logistic approximation of the normal (within ~0.1 everywhere), then Halley
  // steps on the exact CDF: three are enough for full double precision, even far in the tails.
  const double q = std::min(p, 1.0 - p);
  double x = std::sqrt(-2.0 * std::log(q));
  x = x - (2.515517 + 0.802853 * x + 0.010328 * x * x) /
              (1.0 + 1.432788 * x + 0.189269 * x * x + 0.001308 * x * x * x);  // Abramowitz-Stegun 26.2.23
  x = -x;                                                                      // the lower tail
  for (int step = 0; step < 3; ++step) {
    const double error = 0.5 * std::erfc(-x / std::numbers::sqrt2) - q;
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    if (density == 0.0) break;
    const double newton = error / density;
    x -= newton / (1.0 + 0.5 * x * newton);
  }
  return p < 0.5 ? x : -x;
}

std::string roundTripText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FactorDistribution::problem() const {
  const auto finite = [](double v) { return std::isfinite(v); };
  switch (kind) {
    case DistributionKind::uniform:
      if (!finite(low) || !finite(high) || !(low < high)) return "needs finite low < high";
      return "";
    case DistributionKind::log_uniform:
      if (!finite(low) || !finite(high) || !(low > 0.0) || !(low < high))
        return "needs finite 0 < low < high";
      return "";
    case DistributionKind::normal:
      if (!finite(mean) || !finite(standard_deviation) || !(standard_deviation > 0.0))
        return "needs a finite mean and standard_deviation > 0";
      return "";
    case DistributionKind::truncated_normal: {
      if (!finite(mean) || !finite(standard_deviation) || !(standard_deviation > 0.0))
        return "needs a finite mean and standard_deviation > 0";
      if (!finite(low) || !finite(high) || !(low < high)) return "needs finite low < high";
      const double mass = standardNormalCdf((high - mean) / standard_deviation) -
                          standardNormalCdf((low - mean) / standard_deviation);
      if (!(mass > 1e-12)) return "its bounds hold no probability (they lie too far from the mean)";
      return "";
    }
    case DistributionKind::choice:
      if (choices.empty()) return "needs at least one choice";
      return "";
  }
  return "unknown distribution";
}

double FactorDistribution::quantile(double u) const {
  if (!(u > 0.0 && u < 1.0)) throw std::domain_error("FactorDistribution::quantile: u must lie in (0, 1)");
  switch (kind) {
    case DistributionKind::uniform:
      return low + u * (high - low);
    case DistributionKind::log_uniform:
      return std::exp(std::log(low) + u * (std::log(high) - std::log(low)));
    case DistributionKind::normal:
      return mean + standard_deviation * standardNormalQuantile(u);
    case DistributionKind::truncated_normal: {
      const double a = standardNormalCdf((low - mean) / standard_deviation);
      const double b = standardNormalCdf((high - mean) / standard_deviation);
      const double p = std::clamp(a + u * (b - a), 1e-300, 1.0 - 1e-16);
      return std::clamp(mean + standard_deviation * standardNormalQuantile(p), low, high);
    }
    case DistributionKind::choice:
      return std::min(std::floor(u * static_cast<double>(choices.size())),
                      static_cast<double>(choices.size() - 1));
  }
  throw std::logic_error("FactorDistribution::quantile: unknown distribution");
}

std::string FactorDistribution::valueText(double u) const {
  const double value = quantile(u);
  if (kind == DistributionKind::choice) return choices.at(static_cast<std::size_t>(value));
  return roundTripText(value);
}

}  // namespace stylet
