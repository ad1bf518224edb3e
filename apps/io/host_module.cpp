#include "apps/io/host_module.hpp"

#include <dlfcn.h>

#include <vector>

#include "apps/io/child_process.hpp"

namespace stylet {
namespace {

std::vector<std::filesystem::path>& extraDirectories() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}

std::vector<std::filesystem::path> moduleCandidates(const std::string& file_name) {
  const std::filesystem::path exe = thisExecutable().parent_path();
  std::vector<std::filesystem::path> files;
  if (!exe.empty()) {
    files.push_back(exe / file_name);
    files.push_back((exe / STYLET_RELATIVE_MODULE_DIR / file_name).lexically_normal());
  }
  files.push_back(std::filesystem::path(STYLET_INSTALL_MODULE_DIR) / file_name);
  for (const std::filesystem::path& dir : extraDirectories()) files.push_back(dir / file_name);
  return files;
}

}  // namespace

void addHostModuleDirectory(const std::filesystem::path& dir) { extraDirectories().push_back(dir); }

void* openHostModuleEntry(const std::string& file_name, const char* entry_name, const std::string& what,
                          std::filesystem::path& opened_file) {
  std::string searched;
  for (const std::filesystem::path& file : moduleCandidates(file_name)) {
    searched += (searched.empty() ? "" : ", ") + file.string();
    if (!std::filesystem::exists(file)) continue;
    // Never closed: what it made (sensors, geometry, errors) keeps pointing into it.
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* reason = dlerror();
      throw HostModuleError(file.string() + ": cannot load: " + (reason ? reason : "unknown dlopen error"));
    }
    void* entry = dlsym(handle, entry_name);
    if (!entry) throw HostModuleError(file.string() + ": not " + what + " (no " + entry_name + ")");
    opened_file = file;
    return entry;
  }
  throw HostModuleError(what + " " + file_name + " is not installed (searched " + searched +
                        "); it is built with the command (cmake --build build --target stylet)");
}

}  // namespace stylet
