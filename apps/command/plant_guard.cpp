#include "apps/command/plant_guard.hpp"

#include <iostream>

#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"

namespace stylet {

std::optional<std::string> hardwareRefusal(const PlantDriver& plant, const std::string& command,
                                           bool hardware_allowed) {
  const PlantCapabilities c = plant.capabilities();
  if ((c.simulated && !c.hardware) || hardware_allowed) return std::nullopt;
  return "the plant is " + std::string(c.hardware ? "hardware" : "not declared simulated") + "; `stylet " +
         command +
         "` moves hardware only when a person means it: pass --allow-hardware (it then runs through the "
         "host's safety limits)";
}

int reportPlantStop(const std::string& name, const std::exception& failure, SafePlant& plant) {
  const std::string problems = plant.shutDown();
  std::cerr << (dynamic_cast<const SafetyStop*>(&failure) ? "stopped safely: " : "error: ") << name << ": "
            << failure.what() << " ("
            << (problems.empty() ? "tensions released, insertion stopped"
                                 : problems + "; the plant may NOT be in its safe state")
            << ")\n";
  return interruptionRequested() ? interruptionExitCode() : kExitRunStopped;
}

}  // namespace stylet
