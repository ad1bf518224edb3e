#include "apps/command/scenario_batch.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace stylet {
namespace {

// Where a scenario of each mode goes, for the message when it came to the wrong command.
const char* commandFor(const std::string& mode) {
  if (mode == "calibration") return "stylet calibrate";
  if (mode == "open_loop") return "stylet run or stylet compare";
  return "stylet run";
}

std::string listed(const std::vector<std::string>& modes) {
  std::string text;
  for (std::size_t i = 0; i < modes.size(); ++i)
    text += (i == 0 ? "" : i + 1 == modes.size() ? " or " : ", ") + modes[i];
  return text;
}

}  // namespace

void reportScenarioError(const ScenarioError& error) {
  for (const auto& problem : error.problems()) std::cerr << "error: " << problem << "\n";
}

bool prepareScenarioBatch(const ScenarioBatchRequest& request, std::vector<Scenario>& scenarios) {
  bool ok = true;
  for (const auto& file : request.files) {
    try {
      scenarios.push_back(loadScenario(file, request.overrides));
    } catch (const ScenarioError& e) {
      reportScenarioError(e);
      ok = false;
      continue;
    }
    const Scenario& s = scenarios.back();
    if (!request.modes.empty() &&
        std::find(request.modes.begin(), request.modes.end(), s.mode) == request.modes.end()) {
      std::cerr << "error: " << file << ": mode: expected " << listed(request.modes) << " for `stylet "
                << request.command << "`, not " << s.mode << " (run it with `" << commandFor(s.mode)
                << "`)\n";
      ok = false;
    }
  }
  if (!ok) return false;
  if (auto problem = duplicateNameProblem(scenarios)) {
    std::cerr << "error: " << *problem << "\n";
    return false;
  }
  return true;
}

bool loadEachScenario(const std::vector<Scenario>& scenarios,
                      const std::function<void(const Scenario&)>& load) {
  for (const Scenario& s : scenarios) {
    try {
      load(s);
    } catch (const std::exception& e) {
      std::cerr << "error: " << s.source_file << ": " << e.what() << "\n";
      return false;
    }
  }
  return true;
}

bool claimRunFolders(const std::vector<Scenario>& scenarios, const std::string& out_dir,
                     std::vector<RunFolder>& folders) {
  const bool several = scenarios.size() > 1;
  try {
    for (const Scenario& s : scenarios)
      folders.emplace_back(several ? std::filesystem::path(out_dir) / s.name
                                   : std::filesystem::path(out_dir));
  } catch (const RunFolderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace stylet
