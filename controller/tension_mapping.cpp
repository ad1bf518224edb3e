#include "controller/tension_mapping.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stylet {

TensionMapping::TensionMapping(TensionMappingParameters parameters) : parameters_(std::move(parameters)) {
  if (!std::isfinite(parameters_.tendon_angle_offset_rad)) {
    throw std::invalid_argument("tendon angle offset must be finite");
  }
  if (!(std::isfinite(parameters_.max_tension_N) && parameters_.max_tension_N > 0.0)) {
    throw std::invalid_argument("max tension must be a finite number > 0 N");
  }
  for (int j = 0; j < 3; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / 3.0 - parameters_.tendon_angle_offset_rad;
    directions_.col(j) << std::cos(angle), std::sin(angle);
    max_contribution_per_mm_(j) = parameters_.tendon_curves[j].curvature(parameters_.max_tension_N);
  }
}

Eigen::Vector2d TensionMapping::curvatureFromTensions(const Eigen::Vector3d& tensions_N) const {
  Eigen::Vector2d curvature = Eigen::Vector2d::Zero();
  for (int j = 0; j < 3; ++j)
    curvature += parameters_.tendon_curves[j].curvature(tensions_N(j)) * directions_.col(j);
  return curvature;
}

Eigen::Matrix<double, 2, 3> TensionMapping::curvatureJacobian(const Eigen::Vector3d& tensions_N) const {
  Eigen::Matrix<double, 2, 3> jacobian;
  for (int j = 0; j < 3; ++j) {
    const double slope = tensions_N(j) < 0.0 ? 0.0 : parameters_.tendon_curves[j].slope(tensions_N(j));
    jacobian.col(j) = slope * directions_.col(j);
  }
  return jacobian;
}

VirtualInput TensionMapping::virtualInputFromTensions(double insertion_speed_mm_per_s,
                                                      const Eigen::Vector3d& tensions_N,
                                                      Eigen::Matrix<double, 3, 4>* jacobian) const {
  const Eigen::Vector2d curvature = curvatureFromTensions(tensions_N);
  if (jacobian != nullptr) {
    jacobian->setZero();
    (*jacobian)(0, 0) = 1.0;
    jacobian->block<2, 1>(1, 0) = curvature;
    jacobian->block<2, 3>(1, 1) = insertion_speed_mm_per_s * curvatureJacobian(tensions_N);
  }
  return {insertion_speed_mm_per_s, curvature.x() * insertion_speed_mm_per_s,
          curvature.y() * insertion_speed_mm_per_s};
}

TensionRequest TensionMapping::tensionsForCurvature(const Eigen::Vector2d& curvature_per_mm) const {
  // Work in per-tendon curvature contributions k_j = kappa_j(tau_j), k_j in [0, k_max_j]: the problem is then
  // a 3-variable box-constrained linear least squares, min |A k - kappa|. Its optimum has at most two free
  // variables (any two tendon directions are independent, and exact solutions form the line k + t (1,1,1), on
  // which the least-tension point has a tendon at zero), so enumerating the active sets finds it exactly.
  const double tolerance = 1e-12 * std::max(curvature_per_mm.norm(), 1e-6);
  Eigen::Vector3d best_k = Eigen::Vector3d::Zero();
  double best_residual = curvature_per_mm.norm();
  double best_total = 0.0;
  for (int code = 0; code < 27; ++code) {
    int state[3] = {code % 3, (code / 3) % 3, code / 9};  // 0 lower bound, 1 upper bound, 2 free
    Eigen::Vector3d k;
    int free_index[2];
    int free_count = 0;
    for (int j = 0; j < 3; ++j) {
      k(j) = state[j] == 1 ? max_contribution_per_mm_(j) : 0.0;
      if (state[j] == 2) {
        if (free_count == 2) {
          free_count = 3;
          break;
        }
        free_index[free_count++] = j;
      }
    }
    if (free_count == 3) continue;
    if (free_count > 0) {
      Eigen::Vector2d rhs = curvature_per_mm - directions_ * k;
      if (free_count == 1) {
        const Eigen::Vector2d a = directions_.col(free_index[0]);
        k(free_index[0]) = a.dot(rhs) / a.squaredNorm();
      } else {
        Eigen::Matrix2d a;
        a << directions_.col(free_index[0]), directions_.col(free_index[1]);
        const Eigen::Vector2d solution = a.partialPivLu().solve(rhs);
        k(free_index[0]) = solution(0);
        k(free_index[1]) = solution(1);
      }
      bool inside = true;
      for (int f = 0; f < free_count; ++f) {
        const int j = free_index[f];
        inside = inside && k(j) >= -tolerance && k(j) <= max_contribution_per_mm_(j) + tolerance;
      }
      if (!inside) continue;
      k = k.cwiseMax(0.0).cwiseMin(max_contribution_per_mm_);
    }
    const double residual = (directions_ * k - curvature_per_mm).norm();
    double total = 0.0;
    for (int j = 0; j < 3; ++j) total += parameters_.tendon_curves[j].tension(k(j));
    if (residual < best_residual - tolerance ||
        (residual <= best_residual + tolerance && total < best_total)) {
      best_residual = residual;
      best_total = total;
      best_k = k;
    }
  }
  TensionRequest request;
  for (int j = 0; j < 3; ++j) {
    request.tensions_N(j) =
        std::min(parameters_.tendon_curves[j].tension(best_k(j)), parameters_.max_tension_N);
    request.saturated[static_cast<std::size_t>(j)] = best_k(j) >= max_contribution_per_mm_(j) - tolerance;
  }
  request.achieved_curvature_per_mm = directions_ * best_k;
  request.curvature_error_per_mm = best_residual;
  request.reachable = best_residual <= 1e-9 * std::max(curvature_per_mm.norm(), 1e-6);
  return request;
}

TensionRequest TensionMapping::tensionsForVirtualInput(const VirtualInput& input) const {
  const Eigen::Vector2d bend_rates(input(1), input(2));
  const double speed = input(0);
  if (std::abs(speed) < kMinimumInsertionSpeed_mm_per_s) {
    if (bend_rates.norm() == 0.0) return TensionRequest{};
    // Any finite tension is too little; ask for the tendons' limit in the requested direction.
    TensionRequest request =
        tensionsForCurvature(bend_rates.normalized() * 1e3 * max_contribution_per_mm_.maxCoeff());
    request.reachable = false;
    return request;
  }
  return tensionsForCurvature(bend_rates / speed);
}

}  // namespace stylet
