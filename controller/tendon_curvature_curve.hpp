#pragma once
/// @file
/// Curvature produced by one tendon as a function of its tension, kappa_j(tau_j) (paper eq. 12).

#include <string>
#include <vector>

namespace stylet {

/// A monotone piecewise-linear curve through (0 N, 0 1/mm) and the given samples; the last segment is
/// extended beyond the last sample. A single sample gives the paper's linear law kappa = c tau.
class TendonCurvatureCurve final {
 public:
  /// The paper's calibration, c = 3.7e-4 1/(mm N).
  static constexpr double kPaperCurvaturePerTension = 3.7e-4;

  /// kappa = c tau with c [1/(mm N)] > 0.
  static TendonCurvatureCurve linear(double curvature_per_tension_per_mm_N);
  /// Samples with tensions strictly increasing and > 0 [N], curvatures strictly increasing and > 0 [1/mm].
  /// Throws std::invalid_argument otherwise.
  static TendonCurvatureCurve fromSamples(std::vector<double> tensions_N,
                                          std::vector<double> curvatures_per_mm);

  TendonCurvatureCurve() : TendonCurvatureCurve(linear(kPaperCurvaturePerTension)) {}

  /// kappa(tau) [1/mm]; tensions below zero are treated as zero (a tendon cannot push).
  double curvature(double tension_N) const;
  /// d kappa / d tau [1/(mm N)] at tension_N (right derivative at sample points).
  double slope(double tension_N) const;
  /// The tension [N] that gives curvature_per_mm >= 0.
  double tension(double curvature_per_mm) const;

 private:
  TendonCurvatureCurve(std::vector<double> tensions_N, std::vector<double> curvatures_per_mm);
  std::size_t segmentFor(double tension_N) const;

  std::vector<double> tensions_N_;         // starts at 0
  std::vector<double> curvatures_per_mm_;  // starts at 0
};

}  // namespace stylet
