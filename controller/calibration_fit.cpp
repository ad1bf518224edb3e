#include "controller/calibration_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace stylet {

CircleFit fitCircleInPlane(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) throw std::invalid_argument("a circle fit needs at least 3 points");
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixX3d centered(n, 3);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(n);
  for (Eigen::Index i = 0; i < n; ++i)
    centered.row(i) = (points[static_cast<std::size_t>(i)] - mean).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(centered, Eigen::ComputeThinV);
  if (svd.singularValues()(0) < 1e-9) throw std::invalid_argument("the points of a circle fit coincide");
  const Eigen::Vector3d u = svd.matrixV().col(0), v = svd.matrixV().col(1);
  CircleFit fit;
  fit.plane_normal = svd.matrixV().col(2);
  Eigen::VectorXd a(n), b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i) = centered.row(i).dot(u);
    b(i) = centered.row(i).dot(v);
  }
  // Straight line: its residual is the scatter across the principal direction.
  const double line_rms = std::sqrt(b.squaredNorm() / static_cast<double>(n));
  // Algebraic (Kasa) fit: a^2 + b^2 + D a + E b + F = 0.
  Eigen::MatrixX3d design(n, 3);
  design << a, b, Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd rhs = -(a.array().square() + b.array().square()).matrix();
  const Eigen::Vector3d def = design.colPivHouseholderQr().solve(rhs);
  double ca = -def(0) / 2, cb = -def(1) / 2;
  double radius = std::sqrt(std::max(ca * ca + cb * cb - def(2), 0.0));
  if (!(std::isfinite(radius) && radius > 0) || radius > 1e3 * svd.singularValues()(0)) {
    fit.rms_residual_mm = line_rms;
    return fit;
  }
  // Gauss-Newton on the geometric distances |p - c| - r.
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::MatrixX3d jacobian(n, 3);
    Eigen::VectorXd residual(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double da = a(i) - ca, db = b(i) - cb, d = std::hypot(da, db);
      residual(i) = d - radius;
      jacobian.row(i) << -da / d, -db / d, -1.0;
    }
    const Eigen::Vector3d step = jacobian.colPivHouseholderQr().solve(-residual);
    ca += step(0), cb += step(1), radius += step(2);
    if (step.norm() < 1e-12 * (1 + radius)) break;
  }
  double squares = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) squares += std::pow(std::hypot(a(i) - ca, b(i) - cb) - radius, 2);
  const double circle_rms = std::sqrt(squares / static_cast<double>(n));
  if (!(circle_rms < line_rms)) {
    fit.rms_residual_mm = line_rms;
    return fit;
  }
  fit.curvature_per_mm = 1.0 / std::abs(radius);
  fit.rms_residual_mm = circle_rms;
  fit.center_mm = mean + ca * u + cb * v;
  return fit;
}

ProportionalFit fitProportional(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.empty())
    throw std::invalid_argument("a fit needs equally many x and y values");
  double xy = 0.0, xx = 0.0, mean_y = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xy += x[i] * y[i];
    xx += x[i] * x[i];
    mean_y += y[i];
  }
  if (!(xx > 0.0)) throw std::invalid_argument("a proportional fit needs a non-zero x");
  mean_y /= static_cast<double>(y.size());
  ProportionalFit fit;
  fit.slope = xy / xx;
  double residual_squares = 0.0, total_squares = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    fit.residuals.push_back(y[i] - fit.slope * x[i]);
    residual_squares += fit.residuals.back() * fit.residuals.back();
    total_squares += (y[i] - mean_y) * (y[i] - mean_y);
  }
  fit.r_squared =
      total_squares > 0.0 ? 1.0 - residual_squares / total_squares : (residual_squares == 0.0 ? 1.0 : 0.0);
  return fit;
}

}  // namespace stylet
