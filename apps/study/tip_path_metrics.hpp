#pragma once
/// @file
/// Metrics of a run's true tip path (log.csv's x_mm, y_mm, z_mm, one point a step), computed by the study
/// host and named `tip_path.NAME` among a study's metrics and success criteria. They say how far the path is
/// from the paper's model of one constant curvature:
///
/// - `circle_curvature_per_mm`, `circle_rms_mm`: the least-squares circle in the path's best-fit plane
///   (controller/calibration_fit, the calibration's own fit) and the points' distance from it;
/// - `first_half_curvature_per_mm`, `second_half_curvature_per_mm`: the circle through the first, middle and
///   last point of each half of the path (by sample: at a constant insertion speed, halves of the insertion);
/// - `curvature_ratio_halves`: the second half's over the first's (1: constant curvature).
///
/// Points that repeat the one before (the tip at rest before the insertion starts) are dropped first. A path
/// too short or too degenerate for a metric leaves it empty (a null in runs.csv), never a made-up number.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace stylet {

constexpr const char* kTipPathMetricPrefix = "tip_path.";

/// The metric names after the prefix, in the order above.
const std::vector<std::string>& tipPathMetricNames();

/// Whether `path` (a study metric) names a tip path metric: it starts with the prefix.
bool isTipPathMetric(const std::string& path);

/// The curvature [1/mm] of the circle through three points: 2 |u x v| / (|u| |v| |w|); 0 for collinear
/// points; empty when two of them coincide.
std::optional<double> threePointCurvature(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

struct TipPathMetrics {
  std::optional<double> circle_curvature_per_mm, circle_rms_mm, first_half_curvature_per_mm,
      second_half_curvature_per_mm, curvature_ratio_halves;

  /// The metric of that name (after the prefix); empty for an unknown name or an empty metric.
  std::optional<double> byName(const std::string& name) const;
};

TipPathMetrics tipPathMetrics(const std::vector<Eigen::Vector3d>& path_mm);

}  // namespace stylet
