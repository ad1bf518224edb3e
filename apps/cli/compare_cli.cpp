#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/compare/compare_command.hpp"

namespace stylet {

void addCompareCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  options->out_dir = "results/compare";
  CLI::App* compare =
      app.add_subcommand("compare", "Geometric model vs the plant on open-loop profiles (paper Sec. V-B)");
  compare->add_option("scenarios", options->scenario_files, "Scenarios with mode: open_loop")
      ->required()
      ->check(CLI::ExistingFile);
  compare->add_option("--out", options->out_dir, "Output folder (several: one subfolder each)")
      ->capture_default_str();
  addOverridesOption(*compare, options->overrides);
  addAllowHardwareFlag(*compare, options->allow_hardware);
  compare->callback([options, &exit_code] { exit_code = runCompareCommand(*options); });
}

}  // namespace stylet
