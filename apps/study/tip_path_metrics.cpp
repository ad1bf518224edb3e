#include "apps/study/tip_path_metrics.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "controller/calibration_fit.hpp"

namespace stylet {
namespace {

// Closer than this to the point before, a point is the same point (the tip at rest).
constexpr double kSamePointMm = 1e-9;

std::vector<Eigen::Vector3d> withoutRepeats(const std::vector<Eigen::Vector3d>& path) {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : path)
    if (p.allFinite() && (kept.empty() || (p - kept.back()).norm() > kSamePointMm)) kept.push_back(p);
  return kept;
}

}  // namespace

const std::vector<std::string>& tipPathMetricNames() {
  static const std::vector<std::string> names = {"circle_curvature_per_mm", "circle_rms_mm",
                                                 "first_half_curvature_per_mm",
                                                 "second_half_curvature_per_mm", "curvature_ratio_halves"};
  return names;
}

bool isTipPathMetric(const std::string& path) { return path.rfind(kTipPathMetricPrefix, 0) == 0; }

std::optional<double> threePointCurvature(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - b, w = c - a;
  const double product = u.norm() * v.norm() * w.norm();
  if (!(product > 0.0)) return std::nullopt;
  return 2.0 * u.cross(v).norm() / product;
}

std::optional<double> TipPathMetrics::byName(const std::string& name) const {
  if (name == "circle_curvature_per_mm") return circle_curvature_per_mm;
  if (name == "circle_rms_mm") return circle_rms_mm;
  if (name == "first_half_curvature_per_mm") return first_half_curvature_per_mm;
  if (name == "second_half_curvature_per_mm") return second_half_curvature_per_mm;
  if (name == "curvature_ratio_halves") return curvature_ratio_halves;
  return std::nullopt;
}

TipPathMetrics tipPathMetrics(const std::vector<Eigen::Vector3d>& path_mm) {
  const std::vector<Eigen::Vector3d> points = withoutRepeats(path_mm);
  TipPathMetrics m;
  if (points.size() < 3) return m;
  try {
    const CircleFit fit = fitCircleInPlane(points);
    m.circle_curvature_per_mm = fit.curvature_per_mm;
    m.circle_rms_mm = fit.rms_residual_mm;
  } catch (const std::invalid_argument&) {
  }
  // Each half's first, middle and last point; the halves share the path's middle point.
  const std::size_t n = points.size(), middle = (n - 1) / 2;
  if (middle >= 2 && n - 1 - middle >= 2) {
    m.first_half_curvature_per_mm = threePointCurvature(points[0], points[middle / 2], points[middle]);
    m.second_half_curvature_per_mm =
        threePointCurvature(points[middle], points[(middle + n - 1) / 2], points[n - 1]);
  }
  if (m.first_half_curvature_per_mm && m.second_half_curvature_per_mm && *m.first_half_curvature_per_mm > 0.0)
    m.curvature_ratio_halves = *m.second_half_curvature_per_mm / *m.first_half_curvature_per_mm;
  return m;
}

}  // namespace stylet
