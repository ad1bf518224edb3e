#include "apps/cli/commands.hpp"
#include "apps/sweep/sweep_command.hpp"

namespace stylet {

void addSweepCommand(CommandLine& cli) {
  auto o = std::make_shared<SweepOptions>();
  o->out_dir = "results/sweep";
  Subcommand sweep = cli.add("sweep", "Run one scenario over every combination of key values");
  sweep.option("scenario", o->scenario_file, "Scenario YAML file").required().existingFile();
  sweep.option("--vary", o->variations,
               "A key and its values as a YAML list: key.path=[v1, v2, ...] (repeat for a grid)");
  addOverridesOption(sweep, o->overrides, " in every run");
  sweep.option("--out", o->out_dir, "Output folder").showDefault();
  sweep.flag("--force", o->force, "Run a sweep of more than 10000 combinations");
  addAllowHardwareFlag(sweep, o->allow_hardware);
  sweep.flag("--confirm-start-state", o->confirm_start_state,
             "On a plant that cannot reset itself (hardware): before each run, wait for a person to type yes "
             "on standard input once the stylet is back at its start state");
  sweep.runs([o] { return runSweepCommand(*o); });
}

}  // namespace stylet
