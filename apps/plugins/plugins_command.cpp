#include "apps/plugins/plugins_command.hpp"

#include <iostream>

#include "apps/exit_codes.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "plugins/plugin_loader.hpp"

namespace stylet {
namespace {

std::string capabilityText(uint32_t c) {
  std::string text;
  const auto add = [&](uint32_t bit, const char* name) {
    if (c & bit) text += std::string(text.empty() ? "" : ", ") + name;
  };
  add(STYLET_DRIVER_SIMULATED, "simulated");
  add(STYLET_DRIVER_HARDWARE, "hardware");
  add(STYLET_DRIVER_CAN_RESET, "resets itself");
  add(STYLET_DRIVER_NEEDS_HOMING, "needs homing by a person");
  return text.empty() ? "none declared" : text;
}

}  // namespace

int runPluginsCommand() {
  std::cout << "search path:";
  for (const auto& dir : pluginSearchDirectories()) std::cout << " " << dir.string();
  std::cout << "\n";
  for (const auto& p : discoverPlugins()) {
    if (!p.usable) {
      std::cout << "refused  " << p.info.file.string() << "\n    " << p.refusal << "\n";
      continue;
    }
    const PluginInfo& info = p.info;
    const bool driver = info.kind == PluginKind::driver;
    std::cout << pluginKindName(info.kind) << "  " << info.name << " " << info.version << "  "
              << info.file.string() << "\n    " << info.description << "\n";
    if (driver) std::cout << "    capabilities: " << capabilityText(info.capabilities) << "\n";
    std::cout << "    keys (" << (driver ? "plant." : "controller.") << "*):\n";
    for (const KeySpec& k : keySpecsOf(info.keys, driver ? "plant" : "controller")) {
      std::cout << "      " << k.path << ": " << describeExpected(k) << ", default "
                << (k.required               ? "required"
                    : k.default_yaml.empty() ? "none"
                                             : k.default_yaml)
                << "\n        " << k.doc << "\n";
    }
  }
  return kExitOk;
}

}  // namespace stylet
