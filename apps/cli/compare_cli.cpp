#include "apps/cli/commands.hpp"
#include "apps/compare/compare_command.hpp"

namespace stylet {

void addCompareCommand(CommandLine& cli) {
  auto o = std::make_shared<CompareOptions>();
  o->out_dir = "results/compare";
  Subcommand compare =
      cli.add("compare", "Geometric model vs the plant on open-loop profiles (paper Sec. V-B)");
  compare.option("scenarios", o->scenario_files, "Scenarios with mode: open_loop").required().existingFile();
  compare.option("--out", o->out_dir, "Output folder (several: one subfolder each)").showDefault();
  addOverridesOption(compare, o->overrides);
  addAllowHardwareFlag(compare, o->allow_hardware);
  compare.runs([o] { return runCompareCommand(*o); });
}

}  // namespace stylet
