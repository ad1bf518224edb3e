#pragma once
/// @file
/// The random variables a study draws factor values from, each as its quantile function: a value is the
/// quantile of a number u in (0, 1). Plain Monte-Carlo draws u uniformly; a Latin hypercube draws one u from
/// each of N equal strata. Both therefore share one sampling code path.

#include <string>
#include <vector>

namespace stylet {

enum class DistributionKind { uniform, normal, truncated_normal, log_uniform, choice };

struct FactorDistribution {
  DistributionKind kind = DistributionKind::uniform;
  double low = 0, high = 1;                 ///< uniform, log_uniform (both > 0), truncated_normal's bounds
  double mean = 0, standard_deviation = 1;  ///< normal, truncated_normal
  std::vector<std::string> choices;         ///< choice: YAML values, equally likely

  /// Why the parameters are not a distribution (e.g. low >= high, a standard deviation <= 0, log_uniform
  /// bounds <= 0, bounds that hold no probability), or empty.
  std::string problem() const;
  /// The quantile of u (0 < u < 1) as a number; choice distributions give the index of their choice.
  double quantile(double u) const;
  /// The quantile of u as a scenario value text (a number printed to round-trip, or the chosen YAML text).
  std::string valueText(double u) const;
};

/// The standard normal distribution's cumulative distribution function.
double standardNormalCdf(double x);
/// Its inverse, for 0 < p < 1 (about 1e-15 relative accuracy: a rational start refined by Newton steps).
double standardNormalQuantile(double p);

/// A double printed so that reading it back gives the same double (shortest round-trip form).
std::string roundTripText(double value);

}  // namespace stylet
