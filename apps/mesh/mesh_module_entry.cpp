// The entry of stylet-mesh.so: mesh files and mesh distances, handed to a host of the same build only.
#include "anatomy/mesh_file.hpp"
#include "apps/mesh/mesh_module.hpp"

namespace {

const stylet::MeshModule kModule = {stylet::readMeshFile, stylet::makeMeshOrgan};

}  // namespace

extern "C" __attribute__((visibility("default"))) const stylet::MeshModule* stylet_mesh_module(
    const char* host_fingerprint) {
  if (!host_fingerprint || stylet::meshModuleFingerprint() != host_fingerprint) return nullptr;
  return &kModule;
}
