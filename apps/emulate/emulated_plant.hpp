#pragma once
/// @file
/// The plant that stands behind the emulated bench (`emulator.plant_scenario`): loaded and checked the same
/// way by `stylet emulate` and `stylet validate`. The emulated device sends its plant only tendon tensions
/// and the insertion speed, so the plant must be a simulator that applies tensions.

#include <string>

#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"

namespace stylet {

struct EmulatedPlant {
  Scenario scenario;  ///< the plant scenario
  LoadedPlant plant;  ///< created, not started
};

/// Throws ScenarioError (the plant scenario's own problems) or std::runtime_error naming the key
/// emulator.plant_scenario and what is wrong: none given, not a simulator, a plant that applies no tensions.
EmulatedPlant loadEmulatedPlant(const Scenario& bench_scenario);

}  // namespace stylet
