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
  try {
    return openHostModule<MediaModule>(kMediaModuleFileName, kMediaModuleEntryName,
                                       "the camera, video and tracking module", mediaModuleFingerprint(),
                                       &services);
  } catch (const HostModuleError& e) {
    throw MediaModuleError(e.what());
  }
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
