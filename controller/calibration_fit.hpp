#pragma once
/// @file
/// The fits of the paper's calibration (Sec. II-C): a path's curvature from sampled tip positions by a
/// least-squares circle in the path's best-fit plane, and kappa = c tau with zero offset. Units: mm, N.

#include <Eigen/Core>
#include <vector>

namespace stylet {

struct CircleFit {
  double curvature_per_mm = 0.0;  ///< 1 / radius; 0 for a straight path
  double rms_residual_mm = 0.0;   ///< distance of the points from the circle (or line)
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitX();
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
};

/// Needs at least 3 points that are not all coincident; throws std::invalid_argument otherwise.
/// The plane is the points' principal plane; the circle is the geometric least-squares circle in it
/// (algebraic fit refined by Gauss-Newton). A path straighter than the points' scatter reports curvature 0.
CircleFit fitCircleInPlane(const std::vector<Eigen::Vector3d>& points_mm);

struct ProportionalFit {
  double slope = 0.0;             ///< c in y = c x
  double r_squared = 0.0;         ///< 1 - SS_res / SS_tot, SS_tot about the mean of y
  std::vector<double> residuals;  ///< y - c x per point
};

/// Least squares y = c x with zero intercept; needs at least one x != 0 (throws std::invalid_argument).
ProportionalFit fitProportional(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace stylet
