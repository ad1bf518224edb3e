#include "apps/cli/commands.hpp"
#include "apps/run/run_command.hpp"

namespace stylet {

void addRunCommand(CommandLine& cli) {
  auto o = std::make_shared<RunOptions>();
  Subcommand run = cli.add("run", "Run scenarios headless; one run folder each");
  run.option("scenarios", o->scenario_files, "Scenario YAML files").required().existingFile();
  run.option("--out", o->out_dir, "Output folder (several scenarios: one subfolder each)").showDefault();
  addOverridesOption(run, o->overrides);
  run.runs([o] { return runRunCommand(*o); });
}

}  // namespace stylet
