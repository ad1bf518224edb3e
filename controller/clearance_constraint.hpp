#pragma once
/// @file
/// An obstacle the MPC's predicted tip keeps its distance from: the signed distance of a point from the
/// obstacle's surface (negative inside) with its gradient, and the distance to keep. Where the distance comes
/// from (an organ's closed form, a mesh's tree) is the caller's: the controller only evaluates it.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>

namespace stylet {

struct ClearanceConstraint {
  std::string name;
  double required_mm = 0.0;  ///< the tip's centerline keeps at least this from the surface
  /// Returns the signed distance [mm] of point_mm and writes its gradient (unit) into gradient.
  std::function<double(const Eigen::Vector3d& point_mm, Eigen::Vector3d& gradient)> signed_distance;
  /// A ball holding the obstacle, when known (radius -inf: none): distances to it bound the obstacle's from
  /// below, so that far points need no exact query.
  Eigen::Vector3d bound_center_mm = Eigen::Vector3d::Zero();
  double bound_radius_mm = -std::numeric_limits<double>::infinity();
};

}  // namespace stylet
