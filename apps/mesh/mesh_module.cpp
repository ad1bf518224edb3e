#include "apps/mesh/mesh_module.hpp"

#include "apps/io/host_module.hpp"

namespace stylet {
namespace {

const MeshModule* loadMeshModule() {
  std::filesystem::path file;
  void* entry = openHostModuleEntry(kMeshModuleFileName, kMeshModuleEntryName, "the organ mesh module", file);
  const std::string fingerprint = meshModuleFingerprint();
  const MeshModule* module = reinterpret_cast<MeshModuleEntry>(entry)(fingerprint.c_str());
  if (!module)
    throw HostModuleError(file.string() + ": from another build of stylet (this one is " + fingerprint +
                          "); rebuild or reinstall stylet");
  return module;
}

}  // namespace

const MeshModule& meshModule() {
  static const MeshModule* const module = loadMeshModule();
  return *module;
}

}  // namespace stylet
