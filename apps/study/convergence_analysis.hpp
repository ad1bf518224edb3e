#pragma once
/// @file
/// The convergence of a vector (e.g. the final tip, mm) over successive refinements of one discretisation
/// parameter, each level `ratio` times finer than the one before, the first the default:
///
/// - the change d_i = |x_{i+1} - x_i| between consecutive levels;
/// - the observed order p = log(d_i / d_{i+1}) / log(ratio) from each three consecutive levels (none when a
///   change is at the tolerance: the refinement no longer moves the result);
/// - oscillation: two successive changes pointing apart (negative dot product, both above the tolerance) do
///   not converge: no order, and the largest distance of a refined level from the default bounds the error;
/// - otherwise the Richardson estimate of the default's error, d_1 r^p / (r^p - 1) with the first order p
///   (when p > 0.1; a smaller or missing p gives d_1 itself, "not in the asymptotic range").
///
/// The signed estimate (the extrapolated vector minus the default) sums over parameters: the error of the
/// default discretisation as a whole (the sum of lengths bounds it).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace stylet {

struct ConvergenceEstimate {
  std::vector<double> changes;                ///< d_i, one fewer than the levels
  std::vector<std::optional<double>> orders;  ///< from levels i, i+1, i+2; none: a change at the tolerance
  bool oscillating = false;
  /// Richardson: the order p > 0.1 of the first three levels gave the estimate.
  bool asymptotic = false;
  double error_bound =
      0.0;  ///< |signed_error|: the estimate of the default's error, or the oscillation's bound
  Eigen::VectorXd signed_error;  ///< the extrapolated (or farthest refined) vector minus the default's
};

/// Needs two or more levels of equal size and ratio > 1 (throws std::invalid_argument otherwise).
ConvergenceEstimate estimateConvergence(const std::vector<Eigen::VectorXd>& levels, double ratio,
                                        double tolerance = 1e-6);

}  // namespace stylet
