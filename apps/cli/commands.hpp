#pragma once
/// @file
/// The `stylet` subcommands. Each registers itself on the command line in its own file (apps/cli/*_cli.cpp):
/// its options, and a callback that runs it and sets exit_code. A new subcommand is a new file and one line
/// in addCommands (command_list.cpp).

namespace CLI {
class App;
}

namespace stylet {

void addRunCommand(CLI::App& app, int& exit_code);
void addValidateCommand(CLI::App& app, int& exit_code);
void addCalibrateCommand(CLI::App& app, int& exit_code);
void addCompareCommand(CLI::App& app, int& exit_code);
void addSweepCommand(CLI::App& app, int& exit_code);
void addCameraCalibrateCommand(CLI::App& app, int& exit_code);
void addVideoCommand(CLI::App& app, int& exit_code);
void addTrackCommand(CLI::App& app, int& exit_code);
void addEmulateCommand(CLI::App& app, int& exit_code);
void addBenchCompareCommand(CLI::App& app, int& exit_code);
void addSummarizeCommand(CLI::App& app, int& exit_code);
void addPluginsCommand(CLI::App& app, int& exit_code);
void addSchemaCommand(CLI::App& app, int& exit_code);

/// Every subcommand above, in the order `stylet --help` lists them.
void addCommands(CLI::App& app, int& exit_code);

}  // namespace stylet
