#pragma once
/// @file
/// Options several subcommands share, declared once so they read and behave the same everywhere.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace stylet {

/// --set key.path=value (repeatable): overrides a scenario key.
inline void addOverridesOption(CLI::App& command, std::vector<std::string>& overrides,
                               const std::string& scope = "") {
  command.add_option("--set", overrides, "Override a scenario key" + scope + ": key.path=value (YAML value)");
}

/// --allow-hardware: a person means to move a plant that is not simulated (the host's limits still apply).
inline void addAllowHardwareFlag(CLI::App& command, bool& allowed) {
  command.add_flag("--allow-hardware", allowed,
                   "Drive a plant that does not declare itself simulated (bench hardware); the host's safety "
                   "limits apply");
}

}  // namespace stylet
