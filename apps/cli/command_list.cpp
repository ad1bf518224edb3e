#include "apps/cli/commands.hpp"

namespace stylet {

void addCommands(CommandLine& cli) {
  addRunCommand(cli);
  addValidateCommand(cli);
  addPlanCommand(cli);
  addCalibrateCommand(cli);
  addCompareCommand(cli);
  addSweepCommand(cli);
  addStudyCommand(cli);
  addCameraCalibrateCommand(cli);
  addVideoCommand(cli);
  addTrackCommand(cli);
  addEmulateCommand(cli);
  addBenchCompareCommand(cli);
  addSummarizeCommand(cli);
  addPluginsCommand(cli);
  addSchemaCommand(cli);
}

}  // namespace stylet
