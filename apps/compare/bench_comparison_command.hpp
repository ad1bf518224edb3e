#pragma once
/// @file
/// `stylet bench-compare BENCH_RUN SIM_RUN [BENCH_RUN SIM_RUN ...]`: a bench run (through the bench driver,
/// with the emulator's emulator.csv copied beside it by scripts/run_on_emulator.sh) against the same scenario
/// simulated directly. One row per pair: whether the controller plugin is the same file (SHA-256), both final
/// errors, how far the bench's final tip is from the simulated one as its tracker reported it and as the
/// plant behind the emulator really ended, and the bench loop's jitter. Both runs of a pair must have
/// finished (not stopped, failed, interrupted or killed) and be the same experiment: the same reference
/// (scenario.resolved.yaml) for the same time (steps x sample time); otherwise the pair is refused.

#include <string>
#include <vector>

namespace stylet {

struct BenchComparisonOptions {
  std::vector<std::string> run_folders;  ///< pairs: bench, simulated
  double max_difference_mm = 0.0;        ///< > 0: exit 1 when a true final tip differs by more
};

/// 0, 1 when a pair differs by more than max_difference_mm or used different controller binaries, 2 for bad
/// input (a missing or malformed file, a run that did not finish, a pair that is not the same experiment).
int runBenchComparisonCommand(const BenchComparisonOptions& options);

}  // namespace stylet
