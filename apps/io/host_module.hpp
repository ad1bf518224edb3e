#pragma once
/// @file
/// Modules of the host: parts of stylet built with it but kept out of the executable because of the shared
/// libraries they bring (each costs every start of `stylet`, and a study starts one process per run). A
/// module is found beside the executable, in <executable>/../lib/stylet, in the install folder or a folder
/// added below, opened on first use and never closed. Its entry takes the host's fingerprint (the version
/// and the layouts of what its table passes) and returns its table, or nullptr when it is from another build.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace stylet {

class HostModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One more folder to look in, for a host that is not the stylet executable (the Python package).
void addHostModuleDirectory(const std::filesystem::path& dir);

/// The first candidate file that exists, opened, and its symbol `entry_name`. `what` names the module in
/// messages ("the camera, video and tracking module"). Throws HostModuleError naming the files and reason.
void* openHostModuleEntry(const std::string& file_name, const char* entry_name, const std::string& what,
                          std::filesystem::path& opened_file);

/// The module's table: its entry, `const Table* entry(const char* fingerprint, Services...)`, asked with the
/// host's fingerprint. Throws HostModuleError when it cannot be opened or is from another build.
template <typename Table, typename... Services>
const Table* openHostModule(const std::string& file_name, const char* entry_name, const std::string& what,
                            const std::string& fingerprint, Services... services) {
  std::filesystem::path file;
  void* entry = openHostModuleEntry(file_name, entry_name, what, file);
  using Entry = const Table* (*)(const char*, Services...);
  const Table* table = reinterpret_cast<Entry>(entry)(fingerprint.c_str(), services...);
  if (!table)
    throw HostModuleError(file.string() + ": from another build of stylet (this one is " + fingerprint +
                          "); rebuild or reinstall stylet");
  return table;
}

}  // namespace stylet
