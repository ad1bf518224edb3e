#include "controller/tendon_curvature_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stylet {

TendonCurvatureCurve::TendonCurvatureCurve(std::vector<double> tensions_N,
                                           std::vector<double> curvatures_per_mm)
    : tensions_N_(std::move(tensions_N)), curvatures_per_mm_(std::move(curvatures_per_mm)) {}

TendonCurvatureCurve TendonCurvatureCurve::linear(double curvature_per_tension_per_mm_N) {
  if (!(std::isfinite(curvature_per_tension_per_mm_N) && curvature_per_tension_per_mm_N > 0.0)) {
    throw std::invalid_argument("curvature per tension must be a finite number > 0 1/(mm N)");
  }
  return TendonCurvatureCurve({0.0, 1.0}, {0.0, curvature_per_tension_per_mm_N});
}

TendonCurvatureCurve TendonCurvatureCurve::fromSamples(std::vector<double> tensions_N,
                                                       std::vector<double> curvatures_per_mm) {
  if (tensions_N.empty() || tensions_N.size() != curvatures_per_mm.size()) {
    throw std::invalid_argument("curvature curve needs as many tension samples as curvature samples (>= 1)");
  }
  std::vector<double> tensions{0.0}, curvatures{0.0};
  for (std::size_t i = 0; i < tensions_N.size(); ++i) {
    if (!std::isfinite(tensions_N[i]) || !std::isfinite(curvatures_per_mm[i]) ||
        tensions_N[i] <= tensions.back() || curvatures_per_mm[i] <= curvatures.back()) {
      throw std::invalid_argument(
          "curvature curve samples must be finite, with tension > 0 N and curvature > 0 1/mm, both strictly "
          "increasing");
    }
    tensions.push_back(tensions_N[i]);
    curvatures.push_back(curvatures_per_mm[i]);
  }
  return TendonCurvatureCurve(std::move(tensions), std::move(curvatures));
}

std::size_t TendonCurvatureCurve::segmentFor(double tension_N) const {
  const auto upper = std::upper_bound(tensions_N_.begin() + 1, tensions_N_.end() - 1, tension_N);
  return static_cast<std::size_t>(upper - tensions_N_.begin()) - 1;
}

double TendonCurvatureCurve::slope(double tension_N) const {
  const std::size_t i = segmentFor(std::max(tension_N, 0.0));
  return (curvatures_per_mm_[i + 1] - curvatures_per_mm_[i]) / (tensions_N_[i + 1] - tensions_N_[i]);
}

double TendonCurvatureCurve::curvature(double tension_N) const {
  const double t = std::max(tension_N, 0.0);
  const std::size_t i = segmentFor(t);
  return curvatures_per_mm_[i] + slope(t) * (t - tensions_N_[i]);
}

double TendonCurvatureCurve::tension(double curvature_per_mm) const {
  const double k = std::max(curvature_per_mm, 0.0);
  const auto upper = std::upper_bound(curvatures_per_mm_.begin() + 1, curvatures_per_mm_.end() - 1, k);
  const std::size_t i = static_cast<std::size_t>(upper - curvatures_per_mm_.begin()) - 1;
  const double inverse_slope =
      (tensions_N_[i + 1] - tensions_N_[i]) / (curvatures_per_mm_[i + 1] - curvatures_per_mm_[i]);
  return tensions_N_[i] + inverse_slope * (k - curvatures_per_mm_[i]);
}

}  // namespace stylet
