#pragma once
/// @file
/// Virtual-to-physical input mapping (paper eqs. 10-12).
///
/// Tendon j (j = 0, 1, 2) lies at angle alpha_j = 2 pi j / 3 - theta_e and contributes curvature
/// kappa_j(tau_j) along (cos alpha_j, sin alpha_j); the tip curvature is their sum (eq. 11), and the
/// bending rates are u_{x,y} = kappa_{x,y} u_s (eq. 10).

#include <Eigen/Core>
#include <array>

#include "controller/geometric_model.hpp"
#include "controller/tendon_curvature_curve.hpp"

namespace stylet {

struct TensionMappingParameters {
  std::array<TendonCurvatureCurve, 3> tendon_curves{};
  double tendon_angle_offset_rad = 0.0;  ///< theta_e
  double max_tension_N = 7.0;            ///< tendons pull with 0 <= tau <= max_tension_N
};

/// Result of the inverse mapping.
struct TensionRequest {
  Eigen::Vector3d tensions_N = Eigen::Vector3d::Zero();
  Eigen::Vector2d achieved_curvature_per_mm = Eigen::Vector2d::Zero();
  bool reachable = true;                ///< the requested curvature is produced exactly
  std::array<bool, 3> saturated{};      ///< tendon j is at max_tension_N
  double curvature_error_per_mm = 0.0;  ///< |achieved - requested|
};

class TensionMapping final {
 public:
  /// Throws std::invalid_argument on a non-finite offset or a max tension that is not > 0.
  explicit TensionMapping(TensionMappingParameters parameters = {});

  const TensionMappingParameters& parameters() const { return parameters_; }
  double maxTension() const { return parameters_.max_tension_N; }
  /// Unit vector of tendon j's bending direction in the (kappa_x, kappa_y) plane.
  Eigen::Vector2d tendonDirection(int tendon) const { return directions_.col(tendon); }

  /// Forward map eq. 11: (kappa_x, kappa_y) [1/mm] from tensions [N].
  Eigen::Vector2d curvatureFromTensions(const Eigen::Vector3d& tensions_N) const;
  /// d(kappa_x, kappa_y)/d tau [1/(mm N)].
  Eigen::Matrix<double, 2, 3> curvatureJacobian(const Eigen::Vector3d& tensions_N) const;
  /// Forward map eq. 10: (u_s, u_x, u_y); with jacobian non-null also d(u_s, u_x, u_y)/d(u_s, tau_1..3).
  VirtualInput virtualInputFromTensions(double insertion_speed_mm_per_s, const Eigen::Vector3d& tensions_N,
                                        Eigen::Matrix<double, 3, 4>* jacobian = nullptr) const;

  /// Inverse map: bounded least squares min |kappa(tau) - kappa_ref| with 0 <= tau <= max_tension_N; among
  /// the minimizers (the common-mode null space) the least total tension.
  TensionRequest tensionsForCurvature(const Eigen::Vector2d& curvature_per_mm) const;
  /// Inverse of eqs. 10-11. At |u_s| below kMinimumInsertionSpeed no curvature can be realised by insertion:
  /// the result then bends as far as the tendons allow in the requested direction and is flagged unreachable.
  TensionRequest tensionsForVirtualInput(const VirtualInput& input) const;

  static constexpr double kMinimumInsertionSpeed_mm_per_s = 1e-6;

 private:
  TensionMappingParameters parameters_;
  Eigen::Matrix<double, 2, 3> directions_;
  Eigen::Vector3d max_contribution_per_mm_;
};

}  // namespace stylet
