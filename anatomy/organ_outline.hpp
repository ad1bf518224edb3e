#pragma once
/// @file
/// Outlines of an organ for a drawing, from its exact distance: as a camera along a plane's normal sees it
/// (the projection's outline, of the organ or of everything within a margin of it), and its cross-sections
/// by planes (rings drawn in 3-D). Units: mm.

#include <Eigen/Core>
#include <vector>

#include "anatomy/organ_geometry.hpp"

namespace stylet {

using PlaneLine = std::vector<Eigen::Vector2d>;  ///< points in a plane's (u, v) coordinates [mm]
using SpaceLine = std::vector<Eigen::Vector3d>;  ///< points in space [mm]

/// A drawing's plane: orthonormal axes u and v; it is seen along u x v, a point p drawn at (p.u, p.v).
struct DrawingPlane {
  Eigen::Vector3d u_axis = Eigen::Vector3d::UnitZ(), v_axis = Eigen::Vector3d::UnitX();
};

/// The outline of the projection along the plane's normal of all points within `offset_mm` of the organ
/// (0: the organ itself), sampled on about `cells` x `cells` lines of sight across its bounding ball.
/// A mesh organ's line of sight through it measures 0, so its outline is drawn 0.01 mm outside.
std::vector<PlaneLine> projectedOutline(const OrganGeometry& organ, const DrawingPlane& plane,
                                        double offset_mm, int cells = 80);

/// The organ's section by the plane through `point_mm` (a point of it) with axes u and v.
std::vector<SpaceLine> crossSection(const OrganGeometry& organ, const DrawingPlane& plane,
                                    const Eigen::Vector3d& point_mm, int cells = 80);

}  // namespace stylet
