#pragma once
/// @file
/// Between the keys plugins declare and the scenario: their KeySpecs under the plugin's section, the
/// resolved values a plugin receives, and the key reference of everything found on the plugin path.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "apps/scenario/scenario_schema.hpp"
#include "plugins/plugin_configuration.hpp"

namespace stylet {

/// The plugin's keys as scenario keys below `section` ("plant"), applying when only_when_key has one of
/// only_when_values (none when only_when_key is empty).
std::vector<KeySpec> keySpecsOf(const std::vector<PluginKey>& keys, const std::string& section,
                                const std::string& only_when_key = "",
                                const std::vector<std::string>& only_when_values = {});

/// The values of `keys` in a resolved section (absent keys without a default are left out), and the section
/// as YAML text unless with_yaml_text is false.
PluginConfiguration configurationOf(const YAML::Node& resolved_section, const std::vector<PluginKey>& keys,
                                    double loop_period_s, bool with_yaml_text = true);

/// The geometric model's mapping keys that `stylet compare` reads from compare.mapping.
const std::vector<PluginKey>& compareMappingKeys();

/// The host's keys and those of every usable plugin on the plugin path (for `stylet schema`).
std::vector<KeySpec> documentedScenarioKeys();

}  // namespace stylet
