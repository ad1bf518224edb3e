#include "anatomy/organ_surface.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace stylet {
namespace {

constexpr int kRings = 32, kSegments = 64;  // polar rings and azimuthal segments: round enough in a video

// All points within `radius` of the segment from the origin to length * z: a cylinder between two
// hemispheres, with the north pole at the top. Rings from the north pole down, the cylinder between the
// last ring of the upper hemisphere and the first of the lower one.
TriangleMesh capsuleAlongZ(double length, double radius) {
  TriangleMesh mesh;
  const int half_rings = kRings / 2;
  mesh.vertices_mm.emplace_back(0.0, 0.0, length + radius);
  for (int r = 1; r < kRings + 1; ++r) {
    // Rings 1..half_rings on the upper hemisphere (the last one its equator), then the lower one's.
    const bool upper = r <= half_rings;
    const double polar = std::numbers::pi * (upper ? r : r - 1) / kRings;
    const double z = (upper ? length : 0.0) + radius * std::cos(polar);
    for (int s = 0; s < kSegments; ++s) {
      const double azimuth = 2.0 * std::numbers::pi * s / kSegments;
      mesh.vertices_mm.emplace_back(radius * std::sin(polar) * std::cos(azimuth),
                                    radius * std::sin(polar) * std::sin(azimuth), z);
    }
  }
  mesh.vertices_mm.emplace_back(0.0, 0.0, -radius);
  const auto at = [](int ring, int s) {
    return static_cast<std::uint32_t>(1 + (ring - 1) * kSegments + (s % kSegments));
  };
  const auto south = static_cast<std::uint32_t>(mesh.vertices_mm.size() - 1);
  for (int s = 0; s < kSegments; ++s) {
    mesh.triangles.push_back({0, at(1, s), at(1, s + 1)});
    for (int r = 1; r < kRings; ++r) {
      mesh.triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      mesh.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
    mesh.triangles.push_back({at(kRings, s), south, at(kRings, s + 1)});
  }
  return mesh;
}

}  // namespace

TriangleMesh organSurface(const OrganShape& shape) {
  switch (shape.kind) {
    case OrganShapeKind::sphere:
      return ellipsoidMesh(shape.center_mm, Eigen::Vector3d::Constant(shape.radius_mm), kRings, kSegments);
    case OrganShapeKind::ellipsoid:
      return transformed(ellipsoidMesh(Eigen::Vector3d::Zero(), shape.radii_mm, kRings, kSegments),
                         shape.axes, shape.center_mm);
    case OrganShapeKind::capsule: {
      const Eigen::Vector3d axis = shape.end_mm - shape.start_mm;
      const Eigen::Matrix3d rotation =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                             axis.norm() > 0.0 ? axis : Eigen::Vector3d::UnitZ())
              .toRotationMatrix();
      return transformed(capsuleAlongZ(axis.norm(), shape.radius_mm), rotation, shape.start_mm);
    }
    case OrganShapeKind::mesh:
      break;
  }
  return shape.mesh ? *shape.mesh : TriangleMesh{};
}

}  // namespace stylet
