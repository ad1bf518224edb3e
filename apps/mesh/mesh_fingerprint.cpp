// Compiled into the host's loader and into stylet-mesh.so alike: each side's view of the table.
#include "apps/mesh/mesh_module.hpp"

namespace stylet {

std::string meshModuleFingerprint() {
  return std::string("stylet-mesh/1 ") + STYLET_PROJECT_VERSION + " " + std::to_string(sizeof(MeshModule)) +
         ":" + std::to_string(sizeof(TriangleMesh)) + ":" + std::to_string(sizeof(SignedDistance));
}

}  // namespace stylet
