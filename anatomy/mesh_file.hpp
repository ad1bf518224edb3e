#pragma once
/// @file
/// Triangle meshes read from STL, OBJ, PLY and the other formats Assimp reads (the organ surfaces a
/// segmentation exports), every mesh of the file in one, node transforms applied.

#include <stdexcept>
#include <string>

#include "anatomy/triangle_mesh.hpp"

namespace stylet {

class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws MeshFileError naming the file and why (not a mesh, no triangles).
TriangleMesh readMeshFile(const std::string& path);

}  // namespace stylet
