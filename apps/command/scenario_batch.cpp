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

// The files a scenario was read from or names (the scenario, its waypoints, meshes and emulated plant): none
// may be an earlier run's file that claiming the run folder would remove.
void collectNamedFiles(const YAML::Node& node, const std::filesystem::path& base,
                       std::vector<std::filesystem::path>& files, int depth = 0) {
  if (depth > 16 || !node.IsMap()) return;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    if (entry.second.IsScalar() && (key == "file" || key == "plant_scenario") &&
        !entry.second.Scalar().empty()) {
      files.push_back(entry.second.Scalar());
      files.push_back(base / entry.second.Scalar());
    }
    collectNamedFiles(entry.second, base, files, depth + 1);
  }
}

std::vector<std::filesystem::path> scenarioInputFiles(const Scenario& s) {
  std::vector<std::filesystem::path> files = {s.source_file};
  collectNamedFiles(s.resolved, std::filesystem::path(s.source_file).parent_path(), files);
  return files;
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
    std::vector<std::filesystem::path> inputs;  // of every scenario: one run's folder may hold another's file
    for (const Scenario& s : scenarios) {
      const auto files = scenarioInputFiles(s);
      inputs.insert(inputs.end(), files.begin(), files.end());
    }
    for (const Scenario& s : scenarios)
      folders.emplace_back(several ? std::filesystem::path(out_dir) / s.name : std::filesystem::path(out_dir),
                           FolderClaim::exclusive, inputs);
  } catch (const RunFolderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace stylet
