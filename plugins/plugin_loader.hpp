#pragma once
/// @file
/// Finds and loads controller and driver plugins with dlopen, checks their ABI by the policy written in
/// stylet/plugin_api.h, and wraps them as the host's TipController and PlantDriver. Search order for a plugin
/// given by name: the folders in $STYLET_PLUGIN_PATH (':'-separated), the folder of the running executable,
/// <executable>/../lib/stylet (an installed tree), the build folder, the install folder. A name containing
/// '/' or ending in ".so" is a path.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "plugins/plugin_configuration.hpp"
#include "simulation/plant_driver.hpp"
#include "simulation/tip_controller.hpp"

namespace stylet {

enum class PluginKind { controller, driver };
std::string_view pluginKindName(PluginKind kind);

/// A one-line reason a plugin could not be used; what() names the file.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// create() returned no instance: reason() is the plugin's own one-line text.
class PluginConfigurationRejected : public PluginLoadError {
 public:
  PluginConfigurationRejected(const std::string& file, const std::string& reason)
      : PluginLoadError(file + ": rejected its configuration: " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// "libstylet_<kind>_<name>.so"
std::string pluginFileName(PluginKind kind, const std::string& name);
/// $STYLET_PLUGIN_PATH, the folders a host added, beside the executable and <executable>/../lib/stylet, the
/// build tree, the install folder.
std::vector<std::filesystem::path> pluginSearchDirectories();
/// One more folder to search, for a host that is not the stylet executable (the Python package).
void addPluginSearchDirectory(const std::filesystem::path& dir);
/// Throws PluginLoadError listing the folders searched.
std::filesystem::path locatePlugin(PluginKind kind, const std::string& name_or_path);

/// What a plugin says of itself, read without creating an instance.
struct PluginInfo {
  std::filesystem::path file;
  PluginKind kind = PluginKind::controller;
  std::string name, description, version;
  uint32_t abi_version = 0, struct_size = 0;
  uint32_t capabilities = 0;  ///< drivers: STYLET_DRIVER_* bits
  std::vector<PluginKey> keys;
};
/// Throws PluginLoadError.
PluginInfo inspectPlugin(PluginKind kind, const std::string& name_or_path);

/// Loads a controller plugin and creates an instance from its resolved configuration.
std::unique_ptr<TipController> loadControllerPlugin(const std::string& name_or_path,
                                                    const PluginConfiguration& config);
/// Loads a driver plugin and creates an instance (unconfigured) from its resolved configuration.
std::unique_ptr<PlantDriver> loadDriverPlugin(const std::string& name_or_path,
                                              const PluginConfiguration& config);

struct PluginListing {
  PluginInfo info;
  bool usable = false;
  std::string refusal;  ///< why it is not usable
};
/// Every libstylet_*.so in the search folders, with the reason for each one refused.
std::vector<PluginListing> discoverPlugins();

}  // namespace stylet
