#pragma once
/// @file
/// Turns a scene description into triangles for the renderer: opaque ones first, translucent ones after
/// (drawn without depth writes). The vertex array is reused from frame to frame.

#include <cstddef>
#include <vector>

#include "render/scene.hpp"

namespace stylet {

/// Floats per vertex: position (3), normal (3), colour (4), checker pattern (u, v in squares, enabled: 3),
/// second colour (4).
constexpr int kSceneVertexFloats = 17;

struct SceneMesh {
  std::vector<float> vertices;          ///< kSceneVertexFloats per vertex, three vertices per triangle
  std::size_t opaque_vertex_count = 0;  ///< the first vertices; the rest are translucent
  std::size_t vertexCount() const { return vertices.size() / kSceneVertexFloats; }
};

struct MeshDetail {
  int tube_sides = 12;
  int sphere_slices = 16, sphere_stacks = 10;
};

/// Fills `mesh` (its capacity kept) with the scene's triangles.
void buildSceneMesh(const Scene& scene, const MeshDetail& detail, SceneMesh& mesh);

}  // namespace stylet
