#include "apps/emulate/emulated_plant.hpp"

#include <stdexcept>

namespace stylet {

EmulatedPlant loadEmulatedPlant(const Scenario& bench) {
  const std::string where = "emulator.plant_scenario";
  if (bench.emulator_plant_scenario.empty())
    throw std::runtime_error(where +
                             ": the scenario whose plant stands behind the emulated bench is required");
  EmulatedPlant emulated;
  emulated.scenario = loadScenario(bench.emulator_plant_scenario);
  emulated.plant = loadScenarioPlant(emulated.scenario);
  const std::string plant =
      bench.emulator_plant_scenario + " (plant.driver " + emulated.scenario.plant_driver + ")";
  const PlantCapabilities capabilities = emulated.plant.plant->capabilities();
  if (!capabilities.simulated || capabilities.hardware)
    throw std::runtime_error(where + ": " + plant + " is not a simulator; the emulator needs one behind it");
  const std::optional<AppliedInputs> inputs = emulated.plant.plant->appliedInputs();
  if (!inputs)
    throw std::runtime_error(where + ": " + plant +
                             " does not say which inputs it applies (a driver built before plugin ABI 4.3); "
                             "the emulated bench needs a plant that applies tendon tensions");
  if (!inputs->tensions)
    throw std::runtime_error(
        where + ": " + plant +
        " is configured to apply virtual inputs, not tendon tensions; the emulated bench "
        "sends it only tensions and the insertion speed, so it would never bend (its driver's "
        "keys: stylet plugins)");
  return emulated;
}

}  // namespace stylet
