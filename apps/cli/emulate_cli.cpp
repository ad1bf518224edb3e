#include "apps/cli/commands.hpp"
#include "apps/emulate/emulate_command.hpp"

namespace stylet {

void addEmulateCommand(CommandLine& cli) {
  auto o = std::make_shared<EmulateOptions>();
  Subcommand emulate = cli.add(
      "emulate",
      "Emulate the bench's microcontroller on a pseudo-terminal or a loopback TCP port (docs/bench.md)");
  emulate.option("scenario", o->scenario_file, "Bench scenario (its emulator section)")
      .required()
      .existingFile();
  emulate.flag("--pty", o->pty, "Serve on a new pseudo-terminal; prints its path");
  emulate
      .option("--tcp", o->tcp_port,
              "Serve on 127.0.0.1:PORT (0: a free port), one host at a time; a client without HELLO is "
              "dropped when a newer one connects or after 5 s")
      .range(0, 65535);
  emulate.option("--fault", o->faults, "Inject a fault: KIND@TIME[+DURATION][:VALUE] (repeat)");
  emulate.option("--log", o->log_file, "Write the device's state (CSV) as it goes");
  emulate.option("--duration", o->duration_s, "Stop after this many seconds (0: never)").nonNegative();
  emulate.option("--sessions", o->sessions, "TCP: stop after this many host sessions (0: never)")
      .nonNegative();
  addOverridesOption(emulate, o->overrides);
  emulate.runs([o] { return runEmulateCommand(*o); });
}

}  // namespace stylet
