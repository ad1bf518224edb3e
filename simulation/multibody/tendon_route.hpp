#pragma once
/// @file
/// A tendon as a polyline through via points, pulled at its proximal end with a commanded tension (the
/// bench's load-cell-controlled tendon units) and anchored at its last point. Friction along the route
/// follows the capstan law: past a via point that turns the tendon by alpha, the tension changes by
/// exp(-+mu alpha), falling while the tendon is pulled, rising while it is released. Units: mm, N, rad.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace stylet {

struct TendonSegment {
  std::size_t from, to;  ///< via point indices (coincident points are skipped)
  double tension_N;      ///< in this segment, after the capstan losses before it
  double length_mm;
  Eigen::Vector3d direction;  ///< unit, from -> to
};

struct TendonRouteForces {
  double length_mm = 0.0;
  double distal_tension_N = 0.0;         ///< what reaches the anchor
  std::vector<Eigen::Vector3d> force_N;  ///< on each via point; the first is the proximal end's reaction
  /// Each segment pulls its two ends toward each other with its tension: force_N is their sum.
  std::vector<TendonSegment> segments;
};

/// Forces the tendon puts on its via points (world coordinates). Consecutive coincident points are skipped.
/// sliding: +1 while the tendon is pulled (it slides toward the actuator and loses tension distally,
/// exp(-mu alpha) per turn), -1 while it is released (it slides back: exp(+mu alpha), the capstan equation's
/// other branch).
void computeTendonRouteForces(const std::vector<Eigen::Vector3d>& via_points_mm, double proximal_tension_N,
                              double friction_coefficient, TendonRouteForces& out, double sliding = 1.0);

}  // namespace stylet
