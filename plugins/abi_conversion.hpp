#pragma once
/// @file
/// Conversions between the ABI's plain structs and the host's types, used on both sides of the ABI.

#include <stylet/plugin_api.h>

#include "simulation/plant_shape.hpp"
#include "simulation/run_types.hpp"

namespace stylet {

stylet_measurement toAbi(const Measurement& m);
Measurement fromAbi(const stylet_measurement& m);
stylet_command toAbi(const Command& c);
Command fromAbi(const stylet_command& c);

}  // namespace stylet
