#include "apps/cli/commands.hpp"

namespace stylet {

void addCommands(CLI::App& app, int& exit_code) {
  addRunCommand(app, exit_code);
  addValidateCommand(app, exit_code);
  addCalibrateCommand(app, exit_code);
  addCompareCommand(app, exit_code);
  addSweepCommand(app, exit_code);
  addCameraCalibrateCommand(app, exit_code);
  addVideoCommand(app, exit_code);
  addTrackCommand(app, exit_code);
  addEmulateCommand(app, exit_code);
  addBenchCompareCommand(app, exit_code);
  addSummarizeCommand(app, exit_code);
  addPluginsCommand(app, exit_code);
  addSchemaCommand(app, exit_code);
}

}  // namespace stylet
