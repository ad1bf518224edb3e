#include "apps/cli/commands.hpp"
#include "apps/compare/bench_comparison_command.hpp"

namespace stylet {

void addBenchCompareCommand(CommandLine& cli) {
  auto o = std::make_shared<BenchComparisonOptions>();
  Subcommand bench_compare = cli.add(
      "bench-compare", "Bench runs (through the emulator) against the same scenarios simulated directly");
  bench_compare.option("runs", o->run_folders, "Run folders in pairs: BENCH_RUN SIM_RUN ...")
      .required()
      .existingDirectory();
  bench_compare
      .option("--max-difference-mm", o->max_difference_mm,
              "Exit 1 when a true final tip is further than this from the simulated one")
      .nonNegative();
  bench_compare.runs([o] { return runBenchComparisonCommand(*o); });
}

}  // namespace stylet
