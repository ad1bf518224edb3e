#pragma once
/// @file
/// Exposes a C++ PlantDriver as a stylet_driver_api, for driver plugins. A plugin supplies a factory that
/// builds its plant from the configuration; everything else (status codes, errors, conversions) is here.

#include <functional>
#include <memory>
#include <string>

#include "plugins/plugin_config.hpp"
#include "plugins/stylet_plugin_api.h"
#include "simulation/plant_driver.hpp"

namespace stylet {

using PlantFactory = std::unique_ptr<PlantDriver> (*)(const YAML::Node& config);

/// Fills api with functions that forward to the plant made by factory. name and description must outlive it.
void fillDriverApi(stylet_driver_api& api, const char* name, const char* description, PlantFactory factory);

/// Conversions between the ABI's plain structs and the host's types (used by both sides of the ABI).
stylet_measurement toAbi(const Measurement& m);
Measurement fromAbi(const stylet_measurement& m);
stylet_command toAbi(const Command& c);
Command fromAbi(const stylet_command& c);

}  // namespace stylet
