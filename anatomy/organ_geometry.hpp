#pragma once
/// @file
/// The surface of an organ at risk, as a signed distance: how far a point lies outside it (negative inside),
/// with the gradient a constrained controller needs. Pure geometry (Eigen; meshes through FCL): no files, no
/// scenario. Units: mm.

#include <Eigen/Core>
#include <memory>

#include "anatomy/triangle_mesh.hpp"

namespace stylet {

struct SignedDistance {
  double distance_mm = 0.0;                            ///< > 0 outside, < 0 inside
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  ///< unit; the direction the distance grows fastest
};

struct BoundingBall {
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  double radius_mm = 0.0;
};

class OrganGeometry {
 public:
  virtual ~OrganGeometry() = default;
  virtual SignedDistance toPoint(const Eigen::Vector3d& point_mm) const = 0;
  /// The smallest signed distance of any point of the segment a-b (a needle's piece of centerline).
  virtual double toSegment(const Eigen::Vector3d& a_mm, const Eigen::Vector3d& b_mm) const;
  /// A ball holding the whole organ: distance to it bounds the distance to the organ from below.
  virtual BoundingBall boundingBall() const = 0;
};

/// A ball.
std::unique_ptr<OrganGeometry> makeSphereOrgan(const Eigen::Vector3d& center_mm, double radius_mm);
/// All points within radius_mm of the segment start-end (a tube with round ends: the rectum, the urethra).
std::unique_ptr<OrganGeometry> makeCapsuleOrgan(const Eigen::Vector3d& start_mm,
                                                const Eigen::Vector3d& end_mm, double radius_mm);
/// The ellipsoid with semi-axes radii_mm along the columns of `axes` (a rotation, organ to world).
std::unique_ptr<OrganGeometry> makeEllipsoidOrgan(const Eigen::Vector3d& center_mm,
                                                  const Eigen::Matrix3d& axes,
                                                  const Eigen::Vector3d& radii_mm);
/// A closed triangle surface (meshProblem() empty); distances through FCL's bounding-volume tree, the sign
/// from angle-weighted pseudo-normals. In stylet_anatomy_mesh (FCL), not stylet_anatomy.
std::unique_ptr<OrganGeometry> makeMeshOrgan(const TriangleMesh& mesh);

}  // namespace stylet
