#include "apps/scenario/validate_command.hpp"

#include <iostream>

#include "apps/command/scenario_batch.hpp"
#include "apps/emulate/emulated_plant.hpp"
#include "apps/exit_codes.hpp"
#include "apps/run/scenario_runner.hpp"

namespace stylet {

int runValidateCommand(const std::vector<std::string>& scenario_files,
                       const std::vector<std::string>& overrides) {
  std::vector<Scenario> scenarios;
  if (!prepareScenarioBatch({scenario_files, overrides, "validate", {}}, scenarios)) return kExitBadInput;
  // The plugins may reject their configuration too; calibration scenarios use only the plant.
  const bool loaded = loadEachScenario(scenarios, [](const Scenario& s) {
    if (s.mode == "calibration")
      loadScenarioPlant(s);
    else
      loadScenarioPlugins(s);
    if (!s.emulator_plant_scenario.empty()) loadEmulatedPlant(s);  // `stylet emulate` would refuse it
    std::cout << s.source_file << ": ok (" << s.name << ", " << s.steps << " steps)\n";
  });
  if (!loaded) return kExitBadInput;
  return kExitOk;
}

}  // namespace stylet
