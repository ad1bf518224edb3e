#pragma once
/// @file
/// The exit codes of every `stylet` subcommand, and the check every subcommand applies to several scenarios.

#include <optional>
#include <string>
#include <vector>

#include "apps/scenario/scenario.hpp"

namespace stylet {

constexpr int kExitOk = 0;
constexpr int kExitRunStopped =
    1;  ///< a run stopped safely, failed while running, or a result could not be written
constexpr int kExitBadInput = 2;  ///< bad input or an output folder that cannot be used; nothing was run
// 130 and 143: interrupted by SIGINT or SIGTERM (interruptionExitCode()).

/// "two scenarios are named X (a.yaml, b.yaml)" when two share a name (their run folders would collide).
inline std::optional<std::string> duplicateNameProblem(const std::vector<Scenario>& scenarios) {
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (scenarios[i].name == scenarios[j].name)
        return "two scenarios are named " + scenarios[i].name + " (" + scenarios[j].source_file + ", " +
               scenarios[i].source_file + ")";
    }
  }
  return std::nullopt;
}

}  // namespace stylet
