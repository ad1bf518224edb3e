#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/sweep/sweep_command.hpp"

namespace stylet {

void addSweepCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SweepOptions>();
  options->out_dir = "results/sweep";
  CLI::App* sweep = app.add_subcommand("sweep", "Run one scenario over every combination of key values");
  sweep->add_option("scenario", options->scenario_file, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--vary", options->variations,
                    "A key and its values as a YAML list: key.path=[v1, v2, ...] (repeat for a grid)");
  addOverridesOption(*sweep, options->overrides, " in every run");
  sweep->add_option("--out", options->out_dir, "Output folder")->capture_default_str();
  sweep->add_flag("--force", options->force, "Run a sweep of more than 10000 combinations");
  addAllowHardwareFlag(*sweep, options->allow_hardware);
  sweep->callback([options, &exit_code] { exit_code = runSweepCommand(*options); });
}

}  // namespace stylet
