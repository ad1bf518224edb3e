#pragma once
/// @file
/// Writes log.csv as the run goes (a row per step, flushed), then hands the step on (to the run's metrics).
/// What the host's own clock measured (solve time, wall time, loop jitter, deadlines) goes beside it into
/// timing.csv, row for row: log.csv of a simulated run depends on the scenario alone, not on the machine's
/// load, so two runs of one scenario give the same file byte for byte.

#include <filesystem>
#include <string_view>

#include "common/checked_output.hpp"
#include "simulation/closed_loop_run.hpp"
#include "simulation/run_metrics.hpp"

namespace stylet {

/// The 1-based column (gnuplot's numbering) of log.csv's column `name`. Throws std::out_of_range for a name
/// log.csv does not have: plots name what they draw, so a column moved or removed cannot shift them.
int logCsvColumn(std::string_view name);

class StepLog final : public StepObserver {
 public:
  /// Throws OutputError if a file cannot be created.
  StepLog(const std::filesystem::path& csv_path, const std::filesystem::path& timing_csv_path,
          StepObserver& next);
  /// Writes and flushes the row; throws OutputError when the file cannot take it.
  void onStep(const StepRecord& record) override;
  /// Flushes and closes, checked.
  void close() {
    csv_.close();
    timing_.close();
  }

 private:
  CheckedFile csv_, timing_;
  StepObserver& next_;
};

}  // namespace stylet
