#include "apps/sweep/sweep_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "apps/command/plant_guard.hpp"
#include "apps/command/scenario_batch.hpp"
#include "apps/command/start_state_confirmation.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"
#include "apps/sweep/sweep_grid.hpp"
#include "common/checked_output.hpp"
#include "common/csv_field.hpp"
#include "plugins/plugin_loader.hpp"

namespace stylet {
namespace {

struct RunRow {
  bool finished = false;   ///< ran to the end without a safety stop
  bool has_error = false;  ///< closed loop: the error columns mean something
  double final_error_mm = 0, rms_error_mm = 0, max_error_mm = 0;
};

std::string runName(std::size_t index, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(count).size());
  std::string name = std::to_string(index + 1);
  return std::string(width - std::min(width, name.size()), '0') + name;
}

struct SummaryRow {
  std::string key, value;
  int runs = 0, stopped = 0, with_error = 0;
  double final_sum = 0, final_max = 0, rms_sum = 0, max_sum = 0;
  void add(const RunRow& r) {
    ++runs;
    if (!r.finished) ++stopped;
    if (!r.has_error) return;
    ++with_error;
    final_sum += r.final_error_mm, rms_sum += r.rms_error_mm, max_sum += r.max_error_mm;
    final_max = std::max(final_max, r.final_error_mm);
  }
};

// Means over all runs and over the runs of each value of each axis (errors: closed-loop runs only).
std::vector<SummaryRow> summarize(const SweepGrid& grid, const std::vector<RunRow>& rows) {
  std::vector<SummaryRow> summary(1);
  summary[0].key = "all";
  for (const RunRow& r : rows) summary[0].add(r);
  for (std::size_t a = 0; a < grid.axes().size(); ++a) {
    const std::size_t first = summary.size();
    for (const auto& value : grid.axes()[a].values) summary.push_back({grid.axes()[a].key, value});
    for (std::size_t i = 0; i < rows.size(); ++i) summary[first + grid.valueIndices(i)[a]].add(rows[i]);
  }
  return summary;
}

void writeSummary(const std::filesystem::path& file, const std::vector<SummaryRow>& summary) {
  CheckedFile csv(file);
  csv.stream().precision(8);
  csv << "key,value,runs,stopped,mean_final_error_mm,max_final_error_mm,mean_rms_error_mm,mean_max_error_"
         "mm\n";
  std::printf("\n%-40s %5s %8s %15s %14s %14s  %s\n", "over runs with", "runs", "stopped", "mean_final_mm",
              "max_final_mm", "mean_rms_mm", "value");
  for (const SummaryRow& row : summary) {
    csv << csvField(row.key) << ',' << csvField(row.value) << ',' << row.runs << ',' << row.stopped;
    std::printf("%-40s %5d %8d", row.key.c_str(), row.runs, row.stopped);
    if (row.with_error > 0) {
      const double n = row.with_error;
      csv << ',' << row.final_sum / n << ',' << row.final_max << ',' << row.rms_sum / n << ','
          << row.max_sum / n << '\n';
      std::printf(" %15.4f %14.4f %14.4f", row.final_sum / n, row.final_max, row.rms_sum / n);
    } else {
      csv << ",,,,\n";
      std::printf(" %15s %14s %14s", "-", "-", "-");
    }
    std::printf("  %s\n", row.value.c_str());
  }
  csv.close();
}

std::string formatError(bool has_error, double value_mm) {
  if (!has_error) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", value_mm);
  return buffer;
}

}  // namespace

// Loads combination i of the grid (the shared overrides, then the combination's).
Scenario loadCombination(const SweepOptions& options, const SweepGrid& grid, std::size_t i) {
  std::vector<std::string> overrides = options.overrides;
  for (const auto& o : grid.overrides(i)) overrides.push_back(o);
  return loadScenario(options.scenario_file, overrides);
}

int runSweepCommand(const SweepOptions& options) {
  std::unique_ptr<SweepGrid> grid;
  try {
    grid = std::make_unique<SweepGrid>(options.variations);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::optional<std::size_t> count = grid->combinationCount();
  if (!count || (*count > kMaxSweepCombinations && !options.force)) {
    std::cerr << "error: the sweep has " << (count ? std::to_string(*count) : std::string("more than 2^64"))
              << " combinations, beyond the limit of " << kMaxSweepCombinations
              << (count ? " (--force runs them anyway)" : "") << "\n";
    return kExitBadInput;
  }
  // Every combination is checked before anything runs, so a bad value stops the sweep before its first run;
  // they are loaded again one at a time to run, so a large sweep holds one scenario in memory. The plant of
  // each driver a combination names is loaded once: a sweep has no business moving hardware.
  std::string checked_driver;
  std::map<std::string, bool> driver_resets;  // whether each driver's plant resets itself between runs
  for (std::size_t i = 0; i < *count; ++i) {
    try {
      const Scenario s = loadCombination(options, *grid, i);
      if (s.mode == "calibration") {
        std::cerr << "error: " << options.scenario_file
                  << ": mode is calibration: run it with `stylet calibrate`\n";
        return kExitBadInput;
      }
      if (s.plant_driver != checked_driver) {
        checked_driver = s.plant_driver;
        const LoadedPlant plant = loadScenarioPlant(s);
        if (auto refusal = hardwareRefusal(*plant.plant, "sweep", options.allow_hardware)) {
          std::cerr << "error: " << s.source_file << ": " << *refusal << "\n";
          return kExitBadInput;
        }
        driver_resets[s.plant_driver] = plant.plant->capabilities().can_reset;
        if (!driver_resets[s.plant_driver] && *count > 1 && !options.confirm_start_state) {
          std::cerr << "error: " << s.source_file << ": plant.driver " << s.plant_driver
                    << " cannot reset itself: each run after the first would start where the last left the "
                       "needle; pass --confirm-start-state to be asked before each run\n";
          return kExitBadInput;
        }
      }
    } catch (const ScenarioError& e) {
      reportScenarioError(e);
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "error: " << options.scenario_file << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    if (interruptionRequested()) return interruptionExitCode();
  }

  const std::filesystem::path out(options.out_dir);
  std::optional<RunFolder> folder;
  std::unique_ptr<CheckedFile> csv;
  try {
    folder.emplace(out, FolderClaim::exclusive, std::vector<std::filesystem::path>{options.scenario_file});
    // Run folders of an earlier, larger sweep into the same folder would pass for this one's; a runs/ that
    // no sweep left here is not ours to remove.
    std::error_code ec;
    if (std::filesystem::exists(out / "runs", ec)) {
      if (!folder->removedEarlier("sweep.csv"))
        throw RunFolderError(
            (out / "runs").string() +
            " was not left by an earlier sweep into this folder (no sweep.csv of one): move it "
            "away or choose another --out");
      std::filesystem::remove_all(out / "runs", ec);
      if (ec)
        throw RunFolderError((out / "runs").string() +
                             ": cannot remove the earlier sweep's runs: " + ec.message());
    }
    csv = std::make_unique<CheckedFile>(out / "sweep.csv");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  int exit_code = kExitOk;
  std::vector<RunRow> rows;
  try {
    *csv << "run,status,final_error_mm,rms_error_mm,max_error_mm,final_x_mm,final_y_mm,final_z_mm,max_"
            "tension_N,"
            "median_solve_us,wall_time_s";
    for (const auto& axis : grid->axes()) *csv << ',' << csvField(axis.key);
    *csv << ",stop_reason\n";
    csv->stream().precision(10);
    csv->flush();

    std::printf("%-6s %-11s %13s %12s %12s", "run", "status", "final_err_mm", "rms_err_mm", "max_err_mm");
    for (const auto& axis : grid->axes()) std::printf("  %s", axis.key.c_str());
    std::printf("\n");

    for (std::size_t i = 0; i < *count && !interruptionRequested(); ++i) {
      const Scenario s = loadCombination(options, *grid, i);
      const std::string name = runName(i, *count);
      if (!driver_resets[s.plant_driver]) {  // a person says where the plant starts, every run
        if (auto refused = confirmStartState(name, s.plant_driver, std::cin, std::cerr)) {
          std::cerr << "sweep: run " << name << " not started: " << *refused << "; the sweep stops here ("
                    << i << " of " << *count << " runs done)\n";
          exit_code = kExitRunStopped;
          break;
        }
      }
      const RunFolder run_folder(out / "runs" / name);
      const RunReport r = [&] {
        LoadedPlugins plugins;
        try {
          plugins = loadScenarioPlugins(s);
        } catch (const PluginLoadError& e) {
          return failedRunReport(s, run_folder, e.what());  // this combination fails; the others still run
        }
        return runScenario(s, plugins, run_folder, false);
      }();
      const auto& st = r.statistics;
      const RunRow row{r.state == "finished", !s.openLoop(), st.final_error_mm, st.rms_error_mm,
                       st.max_error_mm};
      rows.push_back(row);
      const std::string status = r.state == "finished" ? "ok" : r.state;
      *csv << name << ',' << status << ',';
      if (row.has_error)
        *csv << st.final_error_mm << ',' << st.rms_error_mm << ',' << st.max_error_mm;
      else
        *csv << ",,";
      *csv << ',' << st.final_position_mm.x() << ',' << st.final_position_mm.y() << ','
           << st.final_position_mm.z() << ',' << st.max_tension_N << ',' << r.median_solve_us << ','
           << r.wall_time_s;
      const std::vector<std::size_t> indices = grid->valueIndices(i);
      for (std::size_t a = 0; a < indices.size(); ++a)
        *csv << ',' << csvField(grid->axes()[a].values[indices[a]]);
      *csv << ',' << csvField(r.reason) << '\n';
      csv->flush();  // an interrupted sweep keeps the rows it finished

      std::printf("%-6s %-11s %13s %12s %12s", name.c_str(), status.c_str(),
                  formatError(row.has_error, st.final_error_mm).c_str(),
                  formatError(row.has_error, st.rms_error_mm).c_str(),
                  formatError(row.has_error, st.max_error_mm).c_str());
      for (std::size_t a = 0; a < indices.size(); ++a)
        std::printf("  %s", grid->axes()[a].values[indices[a]].c_str());
      std::printf("\n");
      std::fflush(stdout);
      if (!row.finished) {
        std::cerr << r.state << ": run " << name << ": " << r.reason << " (" << r.outcome.safeStateText()
                  << ")\n";
        exit_code = kExitRunStopped;
      }
    }
    csv->close();
    writeSummary(out / "sweep_summary.csv", summarize(*grid, rows));
  } catch (const std::exception& e) {
    // Runs may already be written: this is a failure while running, not bad input.
    std::cerr << "error: sweep: " << e.what() << "\n";
    return interruptionRequested() ? interruptionExitCode() : kExitRunStopped;
  }
  std::cerr << "results in " << options.out_dir << " (sweep.csv, sweep_summary.csv, runs/)\n";
  return interruptionRequested() ? interruptionExitCode() : exit_code;
}

}  // namespace stylet
