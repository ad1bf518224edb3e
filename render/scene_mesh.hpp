#pragma once
/// @file
/// Turns a scene description into triangles for the renderer: opaque ones first, translucent ones after
/// (drawn without depth writes). The vertex array is reused from frame to frame.

#include <cstddef>
#include <vector>

#include "render/scene.hpp"

namespace stylet {

/// Floats per vertex: position (3), normal (3), colour (4), pattern (3), second colour (4). The pattern is
/// the checkerboard's (u, v) in squares for checkerboards, and a ribbon's (lateral offset from the axis,
/// distance past the far end, radius) in mm for ribbons.
constexpr int kSceneVertexFloats = 17;

struct SceneMesh {
  std::vector<float> vertices;  ///< kSceneVertexFloats per vertex, three vertices per triangle
  /// Order: opaque plain surfaces, opaque checkerboards, ribbons (blended by coverage), then translucent
  /// surfaces (drawn last, plain).
  std::size_t plain_vertex_count = 0, checker_vertex_count = 0, ribbon_vertex_count = 0;
  std::size_t opaqueVertexCount() const {
    return plain_vertex_count + checker_vertex_count + ribbon_vertex_count;
  }
  std::size_t vertexCount() const { return vertices.size() / kSceneVertexFloats; }
};

struct MeshDetail {
  int tube_sides = 12;
  int sphere_slices = 16, sphere_stacks = 10;
};

/// Where the scene is seen from: ribbons face it, translucent boxes show it only their front faces (a gel
/// block tints once), and a pixel at depth z spans z * mm_per_pixel_per_depth mm.
struct MeshViewpoint {
  Eigen::Vector3d eye_mm = Eigen::Vector3d::Zero();
  double mm_per_pixel_per_depth = 1.0 / 500.0;  ///< 1 / focal length in px
};

/// Fills `mesh` (its capacity kept) with the scene's triangles.
void buildSceneMesh(const Scene& scene, const MeshDetail& detail, const MeshViewpoint& view, SceneMesh& mesh);

}  // namespace stylet
