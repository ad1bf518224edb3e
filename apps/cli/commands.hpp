#pragma once
/// @file
/// The `stylet` subcommands. Each registers itself on the command line in its own file (apps/cli/*_cli.cpp):
/// its arguments, and what it runs. A new subcommand is a new file and one line in addCommands
/// (command_list.cpp).

#include <string>
#include <vector>

#include "apps/cli/command_line.hpp"

namespace stylet {

void addRunCommand(CommandLine& cli);
void addValidateCommand(CommandLine& cli);
void addCalibrateCommand(CommandLine& cli);
void addCompareCommand(CommandLine& cli);
void addSweepCommand(CommandLine& cli);
void addStudyCommand(CommandLine& cli);
void addCameraCalibrateCommand(CommandLine& cli);
void addVideoCommand(CommandLine& cli);
void addTrackCommand(CommandLine& cli);
void addEmulateCommand(CommandLine& cli);
void addBenchCompareCommand(CommandLine& cli);
void addSummarizeCommand(CommandLine& cli);
void addPluginsCommand(CommandLine& cli);
void addSchemaCommand(CommandLine& cli);
void addPlanCommand(CommandLine& cli);

/// Every subcommand above, in the order `stylet --help` lists them.
void addCommands(CommandLine& cli);

/// --set key.path=value (repeatable): overrides a scenario key.
inline void addOverridesOption(Subcommand& command, std::vector<std::string>& overrides,
                               const std::string& scope = "") {
  command.option("--set", overrides, "Override a scenario key" + scope + ": key.path=value (YAML value)");
}

/// --allow-hardware: a person means to move a plant that is not simulated (the host's limits still apply).
inline void addAllowHardwareFlag(Subcommand& command, bool& allowed) {
  command.flag(
      "--allow-hardware", allowed,
      "Drive a plant that does not declare itself simulated (bench hardware); the host's safety limits "
      "apply");
}

}  // namespace stylet
