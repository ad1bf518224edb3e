#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/run/run_command.hpp"

namespace stylet {

void addRunCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run scenarios headless; one run folder each");
  run->add_option("scenarios", options->scenario_files, "Scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", options->out_dir, "Output folder (several scenarios: one subfolder each)")
      ->capture_default_str();
  addOverridesOption(*run, options->overrides);
  run->callback([options, &exit_code] { exit_code = runRunCommand(*options); });
}

}  // namespace stylet
