#pragma once
/// @file
/// A validated scenario with every default filled in.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/camera/camera_tip_sensor.hpp"
#include "hardware/bench_emulator.hpp"
#include "plugins/plugin_configuration.hpp"
#include "simulation/gaussian_tip_sensor.hpp"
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

struct Scenario {
  std::string source_file;
  std::string name, description;
  double sample_time_s = 0.05;
  int steps = 210;
  std::string mode;  ///< closed_loop, open_loop (no controller, reference or sensor) or calibration
  bool openLoop() const { return mode == "open_loop"; }
  std::vector<OpenLoopSample> open_loop_profile;  ///< with open_loop
  std::string plant_driver;
  PluginConfiguration plant_config;  ///< the resolved `plant` section, given to the driver plugin
  std::string controller_plugin;
  PluginConfiguration controller_config;  ///< the resolved `controller` section, given to the controller
  std::string input_space, reference_mode;
  ReferenceSpec reference;
  std::string sensor_type = "ideal";  ///< ideal, gaussian or camera
  GaussianSensorSettings gaussian_sensor;
  CameraSensorSettings camera_sensor;
  SafetyLimits safety;
  bool wall_clock_pacing = false;  ///< realtime.pacing: wall_clock
  int sched_fifo_priority = 0;     ///< 0: the scheduler is left alone
  bool lock_memory = false;
  std::string emulator_plant_scenario;   ///< for `stylet emulate`; empty: none given
  EmulatorSettings emulator;             ///< the emulated device, actuators, tracker and faults
  int emulator_sched_fifo_priority = 0;  ///< the emulated firmware loop's SCHED_FIFO priority; 0: none
  bool plots = true;
  bool video = false;  ///< shapes.csv every step and video.mp4 at the end
  int shape_every_steps = 10;
  long max_shape_points = 50000;
  std::optional<double> paper_final_error_mm, paper_max_error_mm;
  std::string paper_figure;
  YAML::Node resolved;  ///< the whole resolved scenario, saved beside the results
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
