#include "apps/mesh/mesh_module.hpp"

#include "apps/io/host_module.hpp"

namespace stylet {

const MeshModule& meshModule() {
  static const MeshModule* const module = openHostModule<MeshModule>(
      kMeshModuleFileName, kMeshModuleEntryName, "the organ mesh module", meshModuleFingerprint());
  return *module;
}

}  // namespace stylet
