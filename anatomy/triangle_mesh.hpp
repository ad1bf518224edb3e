#pragma once
/// @file
/// A triangle surface as plain arrays, and what keeps one from being an organ's closed surface.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace stylet {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_mm;
  std::vector<std::array<std::uint32_t, 3>>
      triangles;  ///< vertex indices, counter-clockwise seen from outside
};

/// Why `mesh` cannot bound an organ: no triangles, a non-finite vertex, an index out of range, a degenerate
/// triangle, an edge not shared by exactly two triangles (not closed, so no inside), two triangles wound
/// against each other (part of it flipped), or the whole wound clockwise from outside (inside out, so inside
/// and outside would swap: refused, not turned, so the file is fixed where it was made). Empty when it can.
std::string meshProblem(const TriangleMesh& mesh);

/// The mesh moved: every vertex p becomes rotation * p + translation_mm.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& translation_mm);

}  // namespace stylet

namespace stylet {

/// A closed triangulated ellipsoid (rings x segments quads, poles fanned): 2 segments (rings - 1) triangles.
/// For tests, benchmarks and drawings of the primitives.
TriangleMesh ellipsoidMesh(const Eigen::Vector3d& center_mm, const Eigen::Vector3d& radii_mm, int rings,
                           int segments);

}  // namespace stylet
