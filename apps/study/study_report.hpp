#pragma once
/// @file
/// `stylet study report DIR`: the runs of a study folder aggregated over all runs and per level of each
/// factor (a grid factor's values; a random factor's quintiles of its drawn values): the success rate with
/// its 95 % Wilson interval and each metric's mean, standard deviation and quantiles. Writes
/// DIR/study_summary.csv and DIR/study_summary.json, plots in DIR/plots/ (gnuplot; optional), and prints the
/// table.

#include <filesystem>
#include <string>
#include <vector>

#include "apps/study/runs_table.hpp"
#include "apps/study/study_statistics.hpp"

namespace stylet {

/// One group of runs: all of them, or one level of one factor.
struct ReportGroup {
  std::string factor;  ///< "all" or the factor's key
  std::string level;   ///< the value, a range "[low, high]" of a random factor's quintile, or "all"
  std::vector<std::size_t> rows;  ///< indices into RunsTable::rows
  std::uint64_t successes = 0;
  RateInterval success;
  std::vector<MetricStatistics> metrics;  ///< one per metric column
};

/// The groups of a table: "all" first, then each factor's levels in order of value.
std::vector<ReportGroup> reportGroups(const RunsTable& table);

/// Writes the summary files and plots; returns the exit code (0, 1 a file could not be written, 2 not a
/// study folder).
int runStudyReportCommand(const std::filesystem::path& study_dir, bool plots);

}  // namespace stylet
