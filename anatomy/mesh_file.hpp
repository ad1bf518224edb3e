#pragma once
/// @file
/// Triangle meshes read from STL, OBJ, PLY and the other formats Assimp reads (the organ surfaces a
/// segmentation exports), every mesh of the file in one, node transforms applied.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "anatomy/triangle_mesh.hpp"

namespace stylet {

class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The budget of a mesh file: bytes, and triangles (or vertices) as a binary STL's or a PLY's header states
/// them, checked before the file is parsed; any other format's triangles are counted as it is read. A
/// segmented organ needs some 10^4-10^5 triangles; 2*10^6 took 28 s and 3.4 GB to load and index.
constexpr std::uint64_t kMaxMeshFileBytes = 64ull << 20;
constexpr std::uint64_t kMaxMeshTriangles = 300000;

/// Why the file is not a mesh to read (not a regular file, or over the budget), or empty.
std::string meshFileBudgetProblem(const std::string& path);

/// Throws MeshFileError naming the file and why (over the budget, not a mesh, no triangles). The files the
/// mesh names beside it (an OBJ's mtllib) are opened only when they are regular files.
TriangleMesh readMeshFile(const std::string& path);

}  // namespace stylet
