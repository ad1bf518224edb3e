// The `stylet` command: each subcommand registers itself (apps/cli/); main parses and dispatches.

#include <iostream>

#include "apps/cli/command_line.hpp"
#include "apps/cli/commands.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/stylet_version.hpp"
#include "stylet/plugin_api.h"

int main(int argc, char** argv) {
  stylet::CommandLine cli("stylet: simulation testbed and bilinear MPC for the OncoReach steerable stylet");
  stylet::addCommands(cli);
  stylet::installInterruptionHandlers();
  int code =
      cli.run(argc, argv,
              std::string("stylet ") + stylet::kStyletVersion + " (commit " + stylet::kStyletGitCommit +
                  ", plugin ABI " + std::to_string(STYLET_PLUGIN_ABI_VERSION) + ")");
  // What the command printed is a result too (a table, a schema): a failed write is not success.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "error: cannot write to standard output\n";
    if (code == stylet::kExitOk) code = stylet::kExitRunStopped;
  }
  return code;
}
