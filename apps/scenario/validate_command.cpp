#include "apps/scenario/validate_command.hpp"

#include <iostream>

#include "apps/command/scenario_batch.hpp"
#include "apps/exit_codes.hpp"
#include "apps/run/scenario_runner.hpp"

namespace stylet {

int runValidateCommand(const std::vector<std::string>& scenario_files,
                       const std::vector<std::string>& overrides) {
  std::vector<Scenario> scenarios;
  std::vector<RunFolder> no_folders;
  if (!prepareScenarioBatch({scenario_files, overrides, "", "validate", {}}, scenarios, no_folders))
    return kExitBadInput;
  for (const auto& s : scenarios) {
    try {
      // The plugins may reject their configuration too; calibration scenarios use only the plant.
      if (s.mode == "calibration") {
        loadScenarioPlant(s);
      } else {
        loadScenarioPlugins(s);
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << s.source_file << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    std::cout << s.source_file << ": ok (" << s.name << ", " << s.steps << " steps)\n";
  }
  return kExitOk;
}

}  // namespace stylet
