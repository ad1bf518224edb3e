#pragma once
/// @file
/// What one study run came to: the run's own summary.json (its state, stop reason and the study's metrics,
/// read by path such as solve_time_us.median), or what the study host saw when there is no summary to trust
/// (a crash, a timeout, bad input), and whether it meets the study's success criteria.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/study/study_definition.hpp"

namespace stylet {

struct RunOutcome {
  /// The summary's state (finished, stopped, failed, interrupted), or the host's verdict: crashed, timeout,
  /// bad_input (the run refused its scenario), no_summary.
  std::string state;
  std::string reason;                               ///< the summary's stop_reason, or what the host saw
  std::vector<std::optional<std::string>> metrics;  ///< one per study metric; none when absent or null
  bool success = false;
};

/// The fields of RUN/summary.json the study reads, or none when there is no readable summary.
struct SummaryFields {
  std::string state, stop_reason;
  std::vector<std::optional<std::string>> values;  ///< one per requested path (numbers as round-trip texts)
};
std::optional<SummaryFields> readSummaryFields(const std::filesystem::path& run_dir,
                                               const std::vector<std::string>& paths);

/// Whether `outcome` meets every criterion (a metric that is absent fails its criterion). Without criteria,
/// success is state == finished. `values` are the criteria's metric values, in the criteria's order.
bool meetsCriteria(const std::vector<SuccessCriterion>& criteria, const std::string& state,
                   const std::vector<std::optional<std::string>>& values);

}  // namespace stylet
