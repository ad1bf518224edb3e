#pragma once
/// @file
/// Writes log.csv as the run goes (a row per step, flushed), then hands the step on (to the run's metrics).

#include <filesystem>

#include "common/checked_output.hpp"
#include "simulation/closed_loop_run.hpp"
#include "simulation/run_metrics.hpp"

namespace stylet {

class StepLog final : public StepObserver {
 public:
  /// Throws OutputError if the file cannot be created.
  StepLog(const std::filesystem::path& csv_path, StepObserver& next);
  /// Writes and flushes the row; throws OutputError when the file cannot take it.
  void onStep(const StepRecord& record) override;
  /// Flushes and closes, checked.
  void close() { csv_.close(); }

 private:
  CheckedFile csv_;
  StepObserver& next_;
};

}  // namespace stylet
