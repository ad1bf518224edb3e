#pragma once
/// @file
/// A validated scenario with every default filled in.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "anatomy/anatomy_scene.hpp"
#include "apps/calibrate/calibration_settings.hpp"
#include "apps/scenario/anatomy_settings.hpp"
#include "apps/sensing/tip_sensor_registry.hpp"
#include "hardware/bench_emulator.hpp"
#include "plugins/plugin_configuration.hpp"
#include "sensing/model_tip_estimator.hpp"
#include "simulation/open_loop_profile.hpp"
#include "simulation/reference_trajectory.hpp"
#include "simulation/safety_limiter.hpp"

namespace stylet {

/// All problems found in one scenario, one per line, each "file:line:column: key: what was expected".
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// A scenario as the host reads it. Its own keys are declared below, a line a member (defaults: the
/// initialisers); the sections with a settings struct of their own (reference, estimator, safety, emulator,
/// calibration) declare theirs beside their members (apps/scenario/host_scenario_keys.cpp gathers them), and
/// each sensor its own (apps/sensing/tip_sensor_registry.cpp).
struct Scenario {
  std::string source_file;
  std::string name, description;
  double sample_time_s = 0.05;
  int steps = 210;
  std::optional<double> duration_s;  ///< the key's member; the loader turns it into steps and drops it
  std::string mode =
      "closed_loop";  ///< closed_loop, open_loop (no controller, reference or sensor), calibration
  bool openLoop() const { return mode == "open_loop"; }
  std::vector<OpenLoopSample> open_loop_profile;  ///< with open_loop
  std::string plant_driver = "geometric";
  PluginConfiguration plant_config;  ///< the resolved `plant` section, given to the driver plugin
  std::string controller_plugin = "bilinear_mpc";
  PluginConfiguration controller_config;  ///< the resolved `controller` section, given to the controller
  std::string input_space, reference_mode;
  ReferenceSpec reference;
  std::string sensor_type;                         ///< sensor.type, closed loops only
  std::shared_ptr<const ConfiguredSensor> sensor;  ///< closed loops: makes the run's tip sensor
  TipEstimatorSettings estimator;                  ///< closed loops: what the controller is given of it
  SafetyLimits safety;
  bool wall_clock_pacing = false;  ///< realtime.pacing: wall_clock
  int sched_fifo_priority = 0;     ///< 0: the scheduler is left alone
  bool lock_memory = false;
  std::string emulator_plant_scenario;      ///< for `stylet emulate`; empty: none given
  EmulatorSettings emulator;                ///< the emulated device, actuators, tracker and faults
  int emulator_sched_fifo_priority = 0;     ///< the emulated firmware loop's SCHED_FIFO priority; 0: none
  std::string emulator_faults;              ///< as given; parsed into emulator.faults
  CalibrationSettings calibration;          ///< with mode: calibration
  AnatomySettings anatomy;                  ///< the anatomy section's own keys
  std::vector<OrganAtRisk> organs_at_risk;  ///< as given, patient frame
  std::shared_ptr<const AnatomyScene> anatomy_scene;  ///< the organs in the entry hole's frame; null: none
  TemplateHole entry_hole;
  std::optional<Eigen::Vector3d> anatomy_target_mm;  ///< anatomy.target_mm in the entry hole's frame
  bool plots = true;
  bool video = false;  ///< shapes.csv every step and video.mp4 at the end
  int shape_every_steps = 10;
  long max_shape_points = 50000;
  std::optional<double> paper_final_error_mm, paper_max_error_mm;
  std::string paper_figure;
  YAML::Node resolved;  ///< the whole resolved scenario, saved beside the results

  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = Scenario;
    const std::string mode_key = "mode";
    k.text("name", &S::name, "Scenario name; defaults to the file name without .yaml.");
    k.text("description", &S::description, "Free text.");
    k.number("sample_time_s", &S::sample_time_s, "s", "Control period Ts.").above(0);
    k.integer("steps", &S::steps, "", "Control steps; the run lasts steps * Ts.").within(1, 1e8);
    k.choice("mode", &S::mode, {"closed_loop", "open_loop", "calibration"},
             "closed_loop: the controller plugin steers the plant toward the reference; open_loop: the plant "
             "plays open_loop.profile (no controller, reference or sensor; `stylet run`, `stylet compare`); "
             "calibration: the calibration section (`stylet calibrate`).");
    k.number("duration_s", &S::duration_s, "s",
             "Alternative to steps: steps = round(duration_s / Ts). Give one of the two.")
        .above(0);
    k.text("plant.driver", &S::plant_driver,
           "Driver plugin: a name (libstylet_driver_<name>.so on the plugin path) or a path to a .so.");
    k.text("controller.plugin", &S::controller_plugin,
           "Controller plugin: a name (libstylet_controller_<name>.so) or a path to a .so.")
        .when(mode_key, {"closed_loop"});
    k.enumChoice(
        "realtime.pacing", &S::wall_clock_pacing, {{"auto", false}, {"wall_clock", true}},
        "auto: hardware drivers pace the loop on the device's clock (their advance() waits), simulators "
        "run as fast as they can; wall_clock: the host also sleeps until t0 + k Ts (absolute deadlines), "
        "so a simulated plant runs in real time.");
    k.integer(
         "realtime.sched_fifo_priority", &S::sched_fifo_priority, "",
         "Run the loop under SCHED_FIFO at this priority (1-99; 0: leave the scheduler alone). A refusal is "
         "reported in summary.json, not fatal.")
        .within(0, 99);
    k.boolean("realtime.lock_memory", &S::lock_memory,
              "mlockall the process before the run (no page faults in the loop); a refusal is reported.");
    k.file(
        "emulator.plant_scenario", &S::emulator_plant_scenario,
        "A scenario whose plant (any simulated driver that takes tensions) stands behind the emulated bench; "
        "`stylet emulate` needs it.");
    k.integer(
         "emulator.sched_fifo_priority", &S::emulator_sched_fifo_priority, "",
         "Run the emulated firmware's loop under SCHED_FIFO at this priority (0: no); its plant thread stays "
         "a normal, lower-priority one. A refusal is reported.")
        .within(0, 99);
    k.text(
        "emulator.faults", &S::emulator_faults,
        "Faults to inject, comma-separated: KIND@TIME[+DURATION][:VALUE], TIME in s after the host's first "
        "ENABLE or \"random\"; KIND one of " +
            faultKindList() + " (docs/bench.md).");
    k.rows(
         "open_loop.profile", &S::open_loop_profile, 5, "s, mm/s, N",
         "Rows [time_s, insertion_speed_mm_per_s, tau_1_N, tau_2_N, tau_3_N], each held until the next row's "
         "time; the first row at 0 s, times increasing.",
         [](const double* r, std::vector<OpenLoopSample>& rows) {
           rows.push_back({r[0], r[1], Eigen::Vector3d(r[2], r[3], r[4])});
         })
        .required()
        .rowMeaning("[time_s, speed_mm_per_s, tau1_N, tau2_N, tau3_N] rows")
        .when(mode_key, {"open_loop"});
    k.boolean("outputs.plots", &S::plots, "Write PNG plots (gnuplot) beside the log.");
    k.boolean(
        "outputs.video", &S::video,
        "Record the plant's whole shape every step (shapes.csv, about 30 KB a step for the multibody plant) "
        "and write video.mp4 through the bench's top camera at the end; `stylet video` makes others from "
        "the same run.");
    k.integer(
         "outputs.shape_every_steps", &S::shape_every_steps, "",
         "centerline.csv gets the plant's whole centerline every this many steps and at the end (0: only at "
         "the end); twist.csv gets the articulated twist every step.")
        .atLeast(0);
    k.integer(
         "outputs.max_shape_points", &S::max_shape_points, "",
         "Bound on the centerline points written to centerline.csv over a run (about 60 bytes each: 3 MB by "
         "default); past it only the final shape is written, and summary.json says so.")
        .within(0, 1e8);
    k.number("paper.final_error_mm", &S::paper_final_error_mm, "mm",
             "The paper's published final error, for display.")
        .atLeast(0);
    k.number("paper.max_error_mm", &S::paper_max_error_mm, "mm",
             "The paper's published max error, for display.")
        .atLeast(0);
    k.text("paper.figure", &S::paper_figure, "Where the paper shows it, e.g. \"Fig. 7(a)\".");
  }
};

/// Reads, validates and resolves a scenario file; `overrides` are "key.path=value" (YAML value) applied
/// first. Throws ScenarioError listing every problem; nothing is run or written.
Scenario loadScenario(const std::string& file, const std::vector<std::string>& overrides = {});

/// "two scenarios are named X (a.yaml, b.yaml)" when two share a name (their run folders would collide).
inline std::optional<std::string> duplicateNameProblem(const std::vector<Scenario>& scenarios) {
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (scenarios[i].name == scenarios[j].name)
        return "two scenarios are named " + scenarios[i].name + " (" + scenarios[j].source_file + ", " +
               scenarios[i].source_file + ")";
    }
  }
  return std::nullopt;
}

/// YAML text of a node, block style.
std::string emitYaml(const YAML::Node& node);

}  // namespace stylet
