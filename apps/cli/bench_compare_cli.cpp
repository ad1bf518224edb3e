#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/compare/bench_comparison_command.hpp"

namespace stylet {

void addBenchCompareCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchComparisonOptions>();
  CLI::App* bench_compare = app.add_subcommand(
      "bench-compare", "Bench runs (through the emulator) against the same scenarios simulated directly");
  bench_compare->add_option("runs", o->run_folders, "Run folders in pairs: BENCH_RUN SIM_RUN ...")
      ->required()
      ->check(CLI::ExistingDirectory);
  bench_compare
      ->add_option("--max-difference-mm", o->max_difference_mm,
                   "Exit 1 when a true final tip is further than this from the simulated one")
      ->check(CLI::NonNegativeNumber);
  bench_compare->callback([o, &exit_code] { exit_code = runBenchComparisonCommand(*o); });
}

}  // namespace stylet
