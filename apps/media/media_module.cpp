#include "apps/media/media_module.hpp"

#include <filesystem>
#include <iostream>

#include "apps/exit_codes.hpp"
#include "apps/io/host_module.hpp"
#include "apps/io/interruption.hpp"

namespace stylet {
namespace {

const MediaModule* loadMediaModule() {
  static const MediaHostServices services = {makeInterruptionImmediate, interruptionRequested,
                                             interruptionExitCode, interruptionText};
  std::filesystem::path file;
  void* entry = nullptr;
  try {
    entry = openHostModuleEntry(kMediaModuleFileName, kMediaModuleEntryName,
                                "the camera, video and tracking module", file);
  } catch (const HostModuleError& e) {
    throw MediaModuleError(e.what());
  }
  const std::string fingerprint = mediaModuleFingerprint();
  const MediaModule* module = reinterpret_cast<MediaModuleEntry>(entry)(fingerprint.c_str(), &services);
  if (!module)
    throw MediaModuleError(file.string() + ": from another build of stylet (this one is " + fingerprint +
                           "); rebuild or reinstall stylet");
  return module;
}

}  // namespace

const MediaModule& mediaModule() {
  static const MediaModule* const module = loadMediaModule();
  return *module;
}

int runMediaCommand(const std::function<int(const MediaModule&)>& command) {
  const MediaModule* module = nullptr;
  try {
    module = &mediaModule();
  } catch (const MediaModuleError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  }
  return command(*module);
}

}  // namespace stylet
