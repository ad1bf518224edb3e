#pragma once
/// @file
/// Runs one resolved scenario: loads its plugins, runs the closed loop and writes the run folder
/// (log.csv, summary.json, scenario.resolved.yaml, plots).

#include <filesystem>
#include <memory>
#include <string>

#include "apps/io/run_folder.hpp"
#include "apps/run/organ_clearance_trace.hpp"
#include "apps/run/step_log.hpp"
#include "apps/scenario/scenario.hpp"
#include "simulation/plant_driver.hpp"
#include "simulation/tip_controller.hpp"

namespace stylet {

/// The plugins of a scenario, loaded and configured (so a bad plugin or configuration fails before any
/// output is written). Throws PluginLoadError.
struct LoadedPlugins {
  std::unique_ptr<TipController> controller;
  std::unique_ptr<PlantDriver> plant;
  std::string controller_file, plant_file;
};
LoadedPlugins loadScenarioPlugins(const Scenario& scenario);

/// Only the scenario's plant (for calibration and comparison). Throws PluginLoadError.
struct LoadedPlant {
  std::unique_ptr<PlantDriver> plant;
  std::string file;
};
LoadedPlant loadScenarioPlant(const Scenario& scenario);

struct RunReport {
  RunStatistics statistics;
  ClosedLoopOutcome outcome;
  double median_solve_us = 0.0, p99_solve_us = 0.0;
  double wall_time_s = 0.0;
  double prediction_step_s = 0.0;  ///< the step the reference preview was sampled at
  bool has_twist = false;          ///< the plant reported the articulated twist (twist.csv written)
  bool shape_truncated = false;    ///< centerline.csv reached outputs.max_shape_points
  std::string state = "running";   ///< running, finished, stopped, interrupted or failed
  std::string reason;              ///< why, unless finished
  double final_tip_twist_rad = 0.0;
  std::string controller_sha256, plant_sha256;     ///< of the plugin files; empty for none (open loop)
  std::string pacing = "none";                     ///< none, wall_clock (the host) or device (the driver)
  std::string scheduling = "off", memory = "off";  ///< realtime.sched_fifo_priority, realtime.lock_memory
  std::string plot_problem;                        ///< empty when the plots were written
  std::string video_problem;                       ///< empty when no video was asked for or it was written
  std::vector<OrganClearance> clearances;          ///< per organ at risk, when the scenario has anatomy
};

/// Runs and writes into the claimed folder: summary.json first with state running, then the log and
/// events.log (lifecycle transitions, device limits, overruns, the stop) as the run goes, the final summary
/// and the plots. Progress goes to stderr when the run takes over a second. A stop
/// request (Ctrl-C) ends it at a step boundary as interrupted. A failure that is not a safe stop of the loop
/// (a sensor or file that cannot be set up) ends it as failed, with the reason in the report and the summary.
/// Throws OutputError when a result cannot be written.
RunReport runScenario(const Scenario& scenario, LoadedPlugins& plugins, const RunFolder& folder,
                      bool show_progress);

/// For a run that could not start (its plugins did not load): summary.json in its folder says failed and why.
RunReport failedRunReport(const Scenario& scenario, const RunFolder& folder, const std::string& reason);

}  // namespace stylet
