#pragma once
/// @file
/// What a command that moves a plant outside `stylet run` does about it: refuse hardware unless a person
/// asked for it, and say how a failed or stopped plant was left.

#include <exception>
#include <optional>
#include <string>

#include "simulation/safe_plant.hpp"

namespace stylet {

/// Why `command` (one with no business moving hardware: compare, calibrate, sweep) refuses this plant: it
/// does not declare itself simulated and the person did not pass --allow-hardware. nullopt: go ahead.
std::optional<std::string> hardwareRefusal(const PlantDriver& plant, const std::string& command,
                                           bool hardware_allowed);

/// Shuts the plant down and prints "stopped safely: NAME: WHY (tensions released, insertion stopped)" for a
/// safety stop, "error: ..." for any other failure, with the shut-down's failures when it had any. Returns
/// the exit code: interrupted (130/143) or run stopped (1).
int reportPlantStop(const std::string& name, const std::exception& failure, SafePlant& plant);

}  // namespace stylet
