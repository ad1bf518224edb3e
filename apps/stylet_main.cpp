// The `stylet` command: each subcommand registers itself (apps/cli/); main parses and dispatches.

#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/cli/commands.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/stylet_version.hpp"
#include "stylet/plugin_api.h"

int main(int argc, char** argv) {
  CLI::App app{"stylet: simulation testbed and bilinear MPC for the OncoReach steerable stylet"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print the version and the git commit, then exit");
  int code = stylet::kExitOk;
  stylet::addCommands(app, code);

  stylet::installInterruptionHandlers();
  try {
    app.parse(argc, argv);  // runs the chosen subcommand's callback
  } catch (const CLI::ParseError& e) {
    // --help is a success; any misuse is bad input (exit 2), not one of CLI11's own codes.
    const int parse_code = app.exit(e);
    return parse_code == 0 ? 0 : stylet::kExitBadInput;
  }
  if (show_version) {
    std::cout << "stylet " << stylet::kStyletVersion << " (commit " << stylet::kStyletGitCommit
              << ", plugin ABI " << STYLET_PLUGIN_ABI_VERSION << ")\n";
  } else if (app.get_subcommands().empty()) {
    std::cerr << app.help();
    return stylet::kExitBadInput;
  }
  // What the command printed is a result too (a table, a schema): a failed write is not success.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "error: cannot write to standard output\n";
    if (code == stylet::kExitOk) code = stylet::kExitRunStopped;
  }
  return code;
}
