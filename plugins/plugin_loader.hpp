#pragma once
/// @file
/// Finds and loads controller and driver plugins with dlopen, checks their ABI, and wraps them as the host's
/// TipController and PlantDriver. Search order for a plugin given by name: the folders in
/// $STYLET_PLUGIN_PATH (':'-separated), the folder of the running executable, the build folder, the install
/// folder. A name containing '/' or ending in ".so" is a path.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

/// "libstylet_<kind>_<name>.so"
std::string pluginFileName(PluginKind kind, const std::string& name);
std::vector<std::filesystem::path> pluginSearchDirectories();
/// Throws PluginLoadError listing the folders searched.
std::filesystem::path locatePlugin(PluginKind kind, const std::string& name_or_path);

/// Loads a controller plugin and creates an instance from config_text (YAML).
std::unique_ptr<TipController> loadControllerPlugin(const std::string& name_or_path,
                                                    const std::string& config_text);
/// Loads a driver plugin and creates an instance from config_text (YAML).
std::unique_ptr<PlantDriver> loadDriverPlugin(const std::string& name_or_path,
                                              const std::string& config_text);

struct PluginListing {
  std::filesystem::path file;
  PluginKind kind = PluginKind::controller;
  std::string name, description;
  bool usable = false;
  std::string refusal;  ///< why it is not usable
};
/// Every libstylet_*.so in the search folders, with the reason for each one refused.
std::vector<PluginListing> discoverPlugins();

}  // namespace stylet
