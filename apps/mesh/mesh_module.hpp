#pragma once
/// @file
/// Organ meshes (Assimp's files, FCL's distances) live in a module of the host, stylet-mesh.so
/// (apps/io/host_module.hpp), opened the first time a scenario names a mesh: the libraries they bring would
/// cost every start of `stylet` ~8 ms, and most runs have no mesh.

#include <memory>
#include <string>

#include "anatomy/organ_geometry.hpp"
#include "anatomy/triangle_mesh.hpp"

namespace stylet {

struct MeshModule {
  TriangleMesh (*read_mesh_file)(const std::string& path);  ///< throws MeshFileError (anatomy/mesh_file.hpp)
  std::unique_ptr<OrganGeometry> (*make_mesh_organ)(const TriangleMesh& mesh);
};

constexpr const char* kMeshModuleFileName = "stylet-mesh.so";
constexpr const char* kMeshModuleEntryName = "stylet_mesh_module";
using MeshModuleEntry = const MeshModule* (*)(const char* host_fingerprint);

/// The version and the layouts the table passes (mesh_fingerprint.cpp, in the host and the module).
std::string meshModuleFingerprint();

/// Opens the module on first use and keeps it. Throws HostModuleError naming the file and why.
const MeshModule& meshModule();

}  // namespace stylet
