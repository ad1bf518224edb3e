#pragma once
/// @file
/// The scenario keys the host reads itself, gathered from the settings structs that declare them beside
/// their members (Scenario, ReferenceSpec, the sensors' settings, SafetyLimits, EmulatorSettings,
/// CalibrationSettings; apps/scenario/settings_keys.hpp), and the compare mapping's keys. The plugins' own
/// sections come from the keys each plugin declares.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "apps/scenario/scenario_schema.hpp"

namespace stylet {

struct Scenario;

/// Every host key, in the order a scenario is resolved (a key's condition is resolved before it).
const std::vector<KeySpec>& hostScenarioKeys();

/// Fills the host's settings of `scenario` from its resolved tree, each struct from its own keys.
void readHostSettings(const YAML::Node& resolved, Scenario& scenario);

/// The host keys whose default does not read back as their member's initialiser (none, unless one was
/// given a default of its own); for the test that no default is written twice.
std::vector<std::string> hostDefaultsThatDiffer();

}  // namespace stylet
