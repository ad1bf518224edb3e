#include "apps/media/media_module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <iostream>
#include <vector>

#include "apps/exit_codes.hpp"
#include "apps/io/child_process.hpp"
#include "apps/io/interruption.hpp"

namespace stylet {
namespace {

// Folders a host that is not the stylet executable (the Python package) names.
std::vector<std::filesystem::path>& extraDirectories() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}

std::vector<std::filesystem::path> mediaModuleCandidates() {
  const std::filesystem::path exe = thisExecutable().parent_path();
  std::vector<std::filesystem::path> files;
  if (!exe.empty()) {
    files.push_back(exe / kMediaModuleFileName);
    files.push_back((exe / STYLET_RELATIVE_MODULE_DIR / kMediaModuleFileName).lexically_normal());
  }
  files.push_back(std::filesystem::path(STYLET_INSTALL_MODULE_DIR) / kMediaModuleFileName);
  for (const std::filesystem::path& dir : extraDirectories()) files.push_back(dir / kMediaModuleFileName);
  return files;
}

const MediaModule* loadMediaModule() {
  static const MediaHostServices services = {makeInterruptionImmediate, interruptionRequested,
                                             interruptionExitCode, interruptionText};
  const std::vector<std::filesystem::path> candidates = mediaModuleCandidates();
  std::string searched;
  for (const std::filesystem::path& file : candidates) {
    searched += (searched.empty() ? "" : ", ") + file.string();
    if (!std::filesystem::exists(file)) continue;
    // Never closed: the sensors and errors it made keep pointing into it.
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* reason = dlerror();
      throw MediaModuleError(file.string() + ": cannot load: " + (reason ? reason : "unknown dlopen error"));
    }
    const auto entry = reinterpret_cast<MediaModuleEntry>(dlsym(handle, kMediaModuleEntryName));
    if (!entry)
      throw MediaModuleError(file.string() + ": not a stylet media module (no " + kMediaModuleEntryName +
                             ")");
    const std::string fingerprint = mediaModuleFingerprint();
    const MediaModule* module = entry(fingerprint.c_str(), &services);
    if (!module)
      throw MediaModuleError(file.string() + ": from another build of stylet (this one is " + fingerprint +
                             "); rebuild or reinstall stylet");
    return module;
  }
  throw MediaModuleError(std::string("the camera, video and tracking module ") + kMediaModuleFileName +
                         " is not installed (searched " + searched +
                         "); it is built with the command (cmake --build build --target stylet)");
}

}  // namespace

void addMediaModuleDirectory(const std::filesystem::path& dir) { extraDirectories().push_back(dir); }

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
