#include "anatomy/triangle_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <utility>

namespace stylet {

std::string meshProblem(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return "it has no triangles";
  for (std::size_t i = 0; i < mesh.vertices_mm.size(); ++i)
    if (!mesh.vertices_mm[i].allFinite()) return "vertex " + std::to_string(i) + " is not finite";
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_uses;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::uint32_t index : tri)
      if (index >= mesh.vertices_mm.size())
        return "triangle " + std::to_string(t) + " names vertex " + std::to_string(index) + " of " +
               std::to_string(mesh.vertices_mm.size());
    const Eigen::Vector3d& a = mesh.vertices_mm[tri[0]];
    const double area2 = (mesh.vertices_mm[tri[1]] - a).cross(mesh.vertices_mm[tri[2]] - a).norm();
    if (!(area2 > 0.0)) return "triangle " + std::to_string(t) + " has no area";
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = tri[k], v = tri[(k + 1) % 3];
      ++edge_uses[{std::min(u, v), std::max(u, v)}];
    }
  }
  for (const auto& [edge, uses] : edge_uses)
    if (uses != 2)
      return "it is not a closed surface: the edge between vertices " + std::to_string(edge.first) + " and " +
             std::to_string(edge.second) + " borders " + std::to_string(uses) + " triangle" +
             (uses == 1 ? "" : "s") + " instead of 2";
  // Inside and outside come from the winding: the two triangles of an edge must run along it in opposite
  // directions, and the whole must turn counter-clockwise seen from outside (a positive enclosed volume).
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> directed;
  double volume_mm3 = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const auto [seen, inserted] = directed.emplace(std::make_pair(tri[k], tri[(k + 1) % 3]), t);
      if (!inserted)
        return "its triangles are not wound consistently: triangles " + std::to_string(seen->second) +
               " and " + std::to_string(t) + " both run from vertex " + std::to_string(tri[k]) + " to " +
               std::to_string(tri[(k + 1) % 3]) + " (part of the surface is flipped)";
    }
    volume_mm3 +=
        mesh.vertices_mm[tri[0]].dot(mesh.vertices_mm[tri[1]].cross(mesh.vertices_mm[tri[2]])) / 6.0;
  }
  if (!(volume_mm3 > 0.0))
    return "it is inside out: its triangles turn clockwise seen from outside (enclosed volume " +
           std::to_string(volume_mm3) +
           " mm^3 in the file's units); reverse the order of every triangle's vertices";
  return "";
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& translation_mm) {
  TriangleMesh moved = mesh;
  for (Eigen::Vector3d& v : moved.vertices_mm) v = rotation * v + translation_mm;
  return moved;
}

}  // namespace stylet

namespace stylet {

TriangleMesh ellipsoidMesh(const Eigen::Vector3d& center_mm, const Eigen::Vector3d& radii_mm, int rings,
                           int segments) {
  TriangleMesh mesh;
  const double pi = 3.14159265358979323846;
  mesh.vertices_mm.push_back(center_mm + Eigen::Vector3d(0, 0, radii_mm.z()));  // north pole
  for (int r = 1; r < rings; ++r) {
    const double polar = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double azimuth = 2.0 * pi * s / segments;
      mesh.vertices_mm.push_back(center_mm +
                                 Eigen::Vector3d(radii_mm.x() * std::sin(polar) * std::cos(azimuth),
                                                 radii_mm.y() * std::sin(polar) * std::sin(azimuth),
                                                 radii_mm.z() * std::cos(polar)));
    }
  }
  mesh.vertices_mm.push_back(center_mm - Eigen::Vector3d(0, 0, radii_mm.z()));  // south pole
  const auto at = [segments](int ring, int s) {
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (s % segments));
  };
  const auto south = static_cast<std::uint32_t>(mesh.vertices_mm.size() - 1);
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.push_back({0, at(1, s), at(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      mesh.triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      mesh.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
    mesh.triangles.push_back({at(rings - 1, s), south, at(rings - 1, s + 1)});
  }
  return mesh;
}

}  // namespace stylet
