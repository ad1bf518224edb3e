#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/emulate/emulate_command.hpp"

namespace stylet {

void addEmulateCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EmulateOptions>();
  CLI::App* emulate = app.add_subcommand(
      "emulate",
      "Emulate the bench's microcontroller on a pseudo-terminal or a loopback TCP port (docs/bench.md)");
  emulate->add_option("scenario", o->scenario_file, "Bench scenario (its emulator section)")
      ->required()
      ->check(CLI::ExistingFile);
  emulate->add_flag("--pty", o->pty, "Serve on a new pseudo-terminal; prints its path");
  emulate->add_option("--tcp", o->tcp_port, "Serve on 127.0.0.1:PORT (0: a free port)")
      ->check(CLI::Range(0, 65535));
  emulate->add_option("--fault", o->faults, "Inject a fault: KIND@TIME[+DURATION][:VALUE] (repeat)");
  emulate->add_option("--log", o->log_file, "Write the device's state (CSV) as it goes");
  emulate->add_option("--duration", o->duration_s, "Stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  emulate->add_option("--sessions", o->sessions, "TCP: stop after this many host sessions (0: never)")
      ->check(CLI::NonNegativeNumber);
  addOverridesOption(*emulate, o->overrides);
  emulate->callback([o, &exit_code] { exit_code = runEmulateCommand(*o); });
}

}  // namespace stylet
