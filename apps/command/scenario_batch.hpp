#pragma once
/// @file
/// The step every scenario subcommand begins with, written once: load every scenario (so one broken file
/// stops everything before anything runs, and every problem is reported), check that each has a mode the
/// command takes and that their names are distinct, load what each needs, and claim their run folders (an
/// unusable --out is bad input with nothing written). Problems go to stderr as "error: FILE:LINE:COLUMN: KEY:
/// ...".

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apps/io/run_folder.hpp"
#include "apps/scenario/scenario.hpp"

namespace stylet {

struct ScenarioBatchRequest {
  std::vector<std::string> files;
  std::vector<std::string> overrides;  ///< "key.path=value", applied to every file
  std::string command;                 ///< the subcommand, for messages ("run", "compare")
  std::vector<std::string> modes;      ///< the scenario modes the command takes; empty: any
};

/// True when every scenario loaded, has a mode the command takes and a distinct name; otherwise the problems
/// are on stderr and nothing has run or been written (exit 2). The command claims its folders after loading
/// what the scenarios need (claimRunFolders), so a plugin that fails is bad input with nothing touched.
bool prepareScenarioBatch(const ScenarioBatchRequest& request, std::vector<Scenario>& scenarios);

/// Claims a run folder per scenario: OUT for one, OUT/NAME for several. False (the problem on stderr) when
/// one cannot be used.
bool claimRunFolders(const std::vector<Scenario>& scenarios, const std::string& out_dir,
                     std::vector<RunFolder>& folders);

/// Runs `load` for each scenario in turn (loading its plugins or its plant, before any folder is claimed); a
/// failure is bad input: "error: FILE: why" on stderr and false, the later scenarios untouched.
bool loadEachScenario(const std::vector<Scenario>& scenarios,
                      const std::function<void(const Scenario&)>& load);

/// Prints a scenario's problems on stderr, one "error: " line each.
void reportScenarioError(const ScenarioError& error);

}  // namespace stylet
