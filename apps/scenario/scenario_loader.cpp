// Scenario loading: the file and its overrides are checked against the host's keys and the keys its plugins
// declare, every default is filled in, and the plugins are asked whether they accept their configuration,
// all before anything runs.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "apps/camera/camera_file.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/scenario/host_scenario_keys.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "apps/scenario/scenario_validator.hpp"
#include "apps/scenario/yaml_tree.hpp"
#include "plugins/plugin_config.hpp"
#include "plugins/plugin_loader.hpp"
#include "plugins/strict_yaml.hpp"
#include "simulation/closed_loop_run.hpp"

namespace stylet {

namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

YAML::Node parseScenarioFile(const std::string& file) {
  YAML::Node root;
  try {
    root = loadStrictYamlFile(file);
  } catch (const StrictYamlError& e) {
    throw ScenarioError(e.problems());
  }
  if (!root.IsMap()) throw ScenarioError({file + ": expected a mapping of scenario keys at the top level"});
  return root;
}

// Applies "key.path=value" overrides; which keys exist is checked with the rest of the tree.
std::set<std::string> applyOverrides(YAML::Node root, const std::vector<std::string>& overrides) {
  std::set<std::string> overridden;
  std::vector<std::string> problems;
  for (const std::string& assignment : overrides) {
    const auto eq = assignment.find('=');
    const std::string path = assignment.substr(0, eq);
    if (eq == std::string::npos || path.empty() || path.front() == '.' || path.back() == '.' ||
        path.find("..") != std::string::npos) {
      problems.push_back("--set " + assignment + ": expected key.path=value");
      continue;
    }
    try {
      assign(root, path, YAML::Load(assignment.substr(eq + 1)));
      overridden.insert(path);
    } catch (const YAML::Exception& e) {
      problems.push_back("--set " + assignment + ": value is not valid YAML: " + e.msg);
    }
  }
  if (!problems.empty()) throw ScenarioError(problems);
  return overridden;
}

// The plugin a scenario names (or the default), inspected for its declared keys.
struct NamedPlugin {
  std::string name;
  std::optional<PluginInfo> info;
};

NamedPlugin namedPlugin(const YAML::Node& root, const std::string& path, const std::string& fallback,
                        PluginKind kind, ScenarioValidator& v, bool report) {
  NamedPlugin plugin{fallback, std::nullopt};
  const YAML::Node given = lookup(root, path);
  if (given) {
    if (!given.IsScalar() || given.Scalar().empty()) {
      if (report)
        v.fail(given, path,
               "expected a plugin name or a path to a .so, got " + ScenarioValidator::shown(given));
      return plugin;
    }
    plugin.name = given.Scalar();
  }
  try {
    plugin.info = inspectPlugin(kind, plugin.name);
  } catch (const PluginLoadError& e) {
    if (report) v.fail(given ? given : root, path, e.what());
  }
  return plugin;
}

// Fills every applicable key from the file or its default; reports keys that do not apply and missing ones.
YAML::Node resolve(const YAML::Node& root, const ScenarioSchema& schema, ScenarioValidator& v) {
  YAML::Node resolved(YAML::NodeType::Map);
  for (const KeySpec& spec : schema.keys()) {
    const YAML::Node given = lookup(root, spec.path);
    if (!spec.only_when_key.empty()) {
      const YAML::Node selector = lookup(resolved, spec.only_when_key);
      const std::string selected = selector ? selector.Scalar() : "";
      const bool applies = std::find(spec.only_when_values.begin(), spec.only_when_values.end(), selected) !=
                           spec.only_when_values.end();
      if (!applies) {
        if (given) v.fail(given, spec.path, "not used when " + spec.only_when_key + " is " + selected);
        continue;
      }
    }
    if (given) {
      assign(resolved, spec.path, YAML::Clone(given));
    } else if (spec.required) {
      const std::string section = spec.path.substr(0, spec.path.rfind('.'));
      const YAML::Node parent = section == spec.path ? root : lookup(root, section);
      v.fail(parent ? parent : root, spec.path, "missing; expected " + describeExpected(spec));
    } else if (!spec.default_yaml.empty()) {
      assign(resolved, spec.path, YAML::Load(spec.default_yaml));
    }
  }
  return resolved;
}

// The checks across keys that the host owns.
void checkHostConsistency(const YAML::Node& root, YAML::Node resolved, const ScenarioSchema& schema,
                          ScenarioValidator& v, const std::string& file) {
  const double ts = resolved["sample_time_s"].as<double>();
  if (!resolved["name"]) resolved["name"] = std::filesystem::path(file).stem().string();
  // The name is a folder name below --out: it must not leave it or collide with its root.
  if (const std::string problem = runNameProblem(resolved["name"].Scalar()); !problem.empty()) {
    const YAML::Node given = lookup(root, "name");
    v.fail(given ? given : root, "name",
           std::string(given ? "" : "(the file's name) ") + "cannot name a run folder: it " + problem);
  }
  if (!resolved["safety"]["controller_deadline_s"]) resolved["safety"]["controller_deadline_s"] = ts;
  if (lookup(root, "duration_s")) {
    if (lookup(root, "steps"))
      v.fail(lookup(root, "duration_s"), "duration_s", "give steps or duration_s, not both");
    const double steps = std::round(resolved["duration_s"].as<double>() / ts);
    if (steps < 1 || steps > 1e8)
      v.fail(lookup(root, "duration_s"), "duration_s", "gives fewer than 1 or more than 1e8 steps");
    resolved["steps"] = static_cast<long long>(steps);
    resolved.remove("duration_s");  // the saved resolved scenario must load again: steps alone
  }
  const std::string lo = "safety.min_insertion_speed_mm_per_s", hi = "safety.max_insertion_speed_mm_per_s";
  if (!(lookup(resolved, lo).as<double>() < lookup(resolved, hi).as<double>()))
    v.fail(lookup(root, lo) ? lookup(root, lo) : lookup(root, hi), lo, "must be below " + hi);
  for (const KeySpec& spec : schema.keys()) {
    if (spec.kind != ValueKind::file) continue;
    if (YAML::Node node = lookup(resolved, spec.path)) v.resolveFile(node, spec.path);
  }
}

// Asks the plugin whether it accepts its configuration (create, then destroy). A reason that starts with one
// of its keys ("horizon: ...") is reported at that key's line.
template <typename Load>
void checkPluginAccepts(const NamedPlugin& plugin, const std::string& section, const YAML::Node& root,
                        ScenarioValidator& v, Load&& load) {
  try {
    load();
  } catch (const PluginConfigurationRejected& e) {
    std::string best;
    for (const PluginKey& key : plugin.info->keys) {
      if (e.reason().rfind(key.path + ":", 0) == 0 && key.path.size() > best.size()) best = key.path;
    }
    if (best.empty()) {
      v.fail(lookup(root, section), section, plugin.name + " rejected its configuration: " + e.reason());
    } else {
      const std::string path = section + "." + best;
      const YAML::Node node = lookup(root, path);
      std::string why = e.reason().substr(best.size() + 1);
      why.erase(0, why.find_first_not_of(' '));
      v.fail(node ? node : lookup(root, section), path, why);
    }
  } catch (const std::exception& e) {
    v.fail(lookup(root, section), section, e.what());
  }
}

Eigen::Vector3d vector3(const YAML::Node& node) {
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

ReferenceSpec referenceSpec(const YAML::Node& r) {
  ReferenceSpec spec;
  const std::string type = r["type"].as<std::string>();
  spec.end_time_s = r["end_time_s"].as<double>();
  if (type == "fixed") {
    spec.type = ReferenceType::fixed;
    spec.target_mm = vector3(r["target_mm"]);
  } else if (type == "line") {
    spec.type = ReferenceType::line;
    spec.start_mm = vector3(r["start_mm"]);
    spec.velocity_mm_per_s = vector3(r["velocity_mm_per_s"]);
  } else if (type == "helix") {
    spec.type = ReferenceType::helix;
    spec.start_mm = vector3(r["start_mm"]);
    spec.speed_mm_per_s = r["speed_mm_per_s"].as<double>();
    spec.radius_mm = r["radius_mm"].as<double>();
    spec.pitch_mm = r["pitch_mm"].as<double>();
  } else if (type == "sinusoid") {
    spec.type = ReferenceType::sinusoid;
    spec.start_mm = vector3(r["start_mm"]);
    spec.axial_speed_mm_per_s = r["axial_speed_mm_per_s"].as<double>();
    spec.amplitude_mm = {r["amplitude_mm"][0].as<double>(), r["amplitude_mm"][1].as<double>()};
    spec.wavelength_mm = {r["wavelength_mm"][0].as<double>(), r["wavelength_mm"][1].as<double>()};
    spec.straight_depth_mm = r["straight_depth_mm"].as<double>();
  } else if (type == "arc") {
    spec.type = ReferenceType::arc;
    spec.start_mm = vector3(r["start_mm"]);
    spec.start_direction = vector3(r["start_direction"]);
    spec.target_mm = vector3(r["target_mm"]);
    spec.speed_mm_per_s = r["speed_mm_per_s"].as<double>();
  } else if (type == "polyline") {
    spec.type = ReferenceType::polyline;
    for (const auto& point : r["waypoints_mm"]) spec.waypoints_mm.push_back(vector3(point));
    spec.speed_mm_per_s = r["speed_mm_per_s"].as<double>();
  } else {
    spec.type = ReferenceType::waypoints_csv;
    readWaypointsCsv(r["file"].as<std::string>(), spec.times_s, spec.points_mm);
  }
  return spec;
}

// The host's keys plus the keys the scenario's plugins declare, and a note per plugin section.
ScenarioSchema scenarioSchemaFor(const NamedPlugin& plant, const NamedPlugin& controller,
                                 std::map<std::string, std::string>& notes) {
  std::vector<KeySpec> keys = hostScenarioKeys();
  if (plant.info) {
    const auto specs = keySpecsOf(plant.info->keys, "plant");
    keys.insert(keys.end(), specs.begin(), specs.end());
    notes["plant"] = "plant.driver " + plant.name;
  }
  if (controller.info) {
    const auto specs = keySpecsOf(controller.info->keys, "controller", "mode", {"closed_loop"});
    keys.insert(keys.end(), specs.begin(), specs.end());
    notes["controller"] = "controller.plugin " + controller.name;
  }
  return ScenarioSchema(std::move(keys));
}

void readOpenLoopProfile(const YAML::Node& resolved, const YAML::Node& root, ScenarioValidator& v,
                         Scenario& s) {
  for (const auto& row : resolved["open_loop"]["profile"]) {
    s.open_loop_profile.push_back(
        {row[0].as<double>(), row[1].as<double>(),
         Eigen::Vector3d(row[2].as<double>(), row[3].as<double>(), row[4].as<double>())});
  }
  try {
    OpenLoopProfile check(s.open_loop_profile);
  } catch (const std::exception& e) {
    v.fail(lookup(root, "open_loop.profile"), "open_loop.profile", e.what());
    throw ScenarioError(v.problems);
  }
  s.reference.type = ReferenceType::fixed;  // unused: open-loop runs report no tracking error
}

void readReference(const YAML::Node& resolved, const YAML::Node& root, ScenarioValidator& v, Scenario& s) {
  try {
    s.reference = referenceSpec(resolved["reference"]);
    ReferenceTrajectory check(s.reference);  // polyline and table consistency
  } catch (const std::exception& e) {
    v.fail(lookup(root, "reference"), "reference", e.what());
    throw ScenarioError(v.problems);
  }
  // Shown in summaries when the controller has them (the bilinear MPC does).
  const YAML::Node c = resolved["controller"];
  if (c["input_space"]) s.input_space = c["input_space"].as<std::string>();
  if (c["reference_mode"]) s.reference_mode = c["reference_mode"].as<std::string>();
}

// `stylet compare` reads compare.mapping itself: its calibration file is checked here like the plugins' ones.
void checkCompareMapping(const YAML::Node& resolved, const YAML::Node& root, ScenarioValidator& v) {
  const PluginConfiguration mapping =
      configurationOf(resolved["compare"]["mapping"], compareMappingKeys(), 0.05);
  try {
    readTensionMapping(sdk::Config(mapping.view()), "", "compare.mapping");
  } catch (const std::exception& e) {
    const YAML::Node node = lookup(root, "compare.mapping.calibration_file");
    v.fail(node ? node : lookup(root, "compare.mapping"), "compare.mapping", e.what());
  }
}

void readCameraSensor(const YAML::Node& sensor, const YAML::Node& root, ScenarioValidator& v, Scenario& s) {
  CameraSensorSettings& c = s.camera_sensor;
  c.views = sensor["views"].as<int>();
  // A file key left empty is absent from the resolved scenario.
  const auto file = [&](const char* key) {
    return sensor[key] ? sensor[key].as<std::string>() : std::string();
  };
  c.true_camera_file = file("true_camera_file");
  c.camera_file = file("camera_file");
  c.frame_rate_hz = sensor["frame_rate_hz"].as<double>();
  c.latency_frames = sensor["latency_frames"].as<int>();
  c.exposure_subframes = sensor["exposure_subframes"].as<int>();
  c.exposure_s = sensor["exposure_s"].as<double>();
  c.pixel_noise_std = sensor["pixel_noise_std"].as<double>();
  c.seed = sensor["seed"].as<std::uint64_t>();
  c.max_lost_s = sensor["max_lost_s"].as<double>();
  c.plane.point_mm = vector3(sensor["plane_point_mm"]);
  c.plane.normal = vector3(sensor["plane_normal"]);
  c.entry_point_mm = vector3(sensor["entry_point_mm"]);
  c.insertion_direction = vector3(sensor["insertion_direction"]);
  if (!(c.insertion_direction.norm() > 1e-9))
    v.fail(lookup(root, "sensor.insertion_direction"), "sensor.insertion_direction", "must not be zero");
  c.needle_radius_mm = sensor["needle_radius_mm"].as<double>();
  const YAML::Node t = sensor["tracker"];
  const Eigen::Vector3d weights = vector3(t["channel_weights"]);
  c.tracker.channel_weights = {weights.x(), weights.y(), weights.z()};
  c.tracker.channel_offset = t["channel_offset"].as<double>();
  c.tracker.threshold = t["threshold"].as<double>();
  c.tracker.opening_radius_px = t["opening_radius_px"].as<int>();
  c.tracker.min_area_px = t["min_area_px"].as<int>();
  c.tracker.max_gap_px = t["max_gap_px"].as<double>();
  c.tracker.border_margin_px = t["border_margin_px"].as<double>();
  c.tracker.axis_length_px = t["axis_length_px"].as<double>();
  if (!(c.plane.normal.norm() > 1e-9))
    v.fail(lookup(root, "sensor.plane_normal"), "sensor.plane_normal", "must not be zero");
  c.plane.normal.normalize();
  if (c.exposure_subframes > 1 && !(c.exposure_s > 0.0))
    v.fail(lookup(root, "sensor.exposure_s"), "sensor.exposure_s",
           "must be above 0 with exposure_subframes > 1");
  if (auto problem = trackerSettingsProblem(c.tracker))
    v.fail(lookup(root, "sensor.tracker"), "sensor.tracker", *problem);
  // The camera files are read now, so that a broken one is reported with the scenario's other problems.
  for (const char* key : {"true_camera_file", "camera_file"}) {
    const std::string name = file(key);
    if (name.empty()) continue;
    const std::string path = std::string("sensor.") + key;
    try {
      const CameraFile cameras = readCameraFile(name);
      if (static_cast<int>(cameras.cameras.size()) < c.views)
        v.fail(lookup(root, path), path,
               name + " has " + std::to_string(cameras.cameras.size()) + " camera(s); sensor.views = " +
                   std::to_string(c.views) + " needs " + std::to_string(c.views));
    } catch (const CameraFileError& e) {
      v.fail(lookup(root, path), path, e.what());
    }
  }
}

void readSensor(const YAML::Node& sensor, const YAML::Node& root, ScenarioValidator& v, Scenario& s) {
  s.sensor_type = sensor["type"].as<std::string>();
  if (s.sensor_type == "gaussian") {
    s.gaussian_sensor.position_noise_std_mm = sensor["position_noise_std_mm"].as<double>();
    s.gaussian_sensor.direction_noise_std_rad = sensor["direction_noise_std_rad"].as<double>();
    s.gaussian_sensor.seed = sensor["seed"].as<std::uint64_t>();
  }
  if (s.sensor_type == "camera") readCameraSensor(sensor, root, v, s);
}

// The emulator's section: the device it reports, its actuators and tracker, and its faults (checked here, so
// a misspelt fault is found with the scenario's other problems).
void readEmulator(const YAML::Node& resolved, const YAML::Node& root, ScenarioValidator& v, Scenario& s) {
  const YAML::Node e = resolved["emulator"];
  if (e["plant_scenario"]) s.emulator_plant_scenario = e["plant_scenario"].as<std::string>();
  EmulatorSettings& m = s.emulator;
  const YAML::Node d = e["device"], a = e["actuators"], t = e["tracker"];
  const auto micro = [](const YAML::Node& n) { return std::llround(1e3 * n.as<double>()); };
  m.device.max_tension_mN = static_cast<std::uint32_t>(micro(d["max_tension_N"]));
  m.device.max_speed_um_per_s = static_cast<std::int32_t>(micro(d["max_speed_mm_per_s"]));
  m.device.min_speed_um_per_s = static_cast<std::int32_t>(micro(d["min_speed_mm_per_s"]));
  m.device.max_depth_um = static_cast<std::int32_t>(micro(d["max_depth_mm"]));
  m.device.watchdog_ms = d["watchdog_ms"].as<std::uint16_t>();
  m.device.state_period_ms = d["state_period_ms"].as<std::uint16_t>();
  ActuatorDynamics& x = m.dynamics;
  x.tension_bandwidth_hz = a["tension_bandwidth_hz"].as<double>();
  x.tension_rate_limit_N_per_s = a["tension_rate_limit_N_per_s"].as<double>();
  x.load_cell_noise_N = a["load_cell_noise_N"].as<double>();
  x.load_cell_resolution_N = a["load_cell_resolution_N"].as<double>();
  x.max_speed_mm_per_s = a["max_speed_mm_per_s"].as<double>();
  x.encoder_resolution_mm = a["encoder_resolution_mm"].as<double>();
  x.backlash_mm = a["backlash_mm"].as<double>();
  x.stall_detect_s = a["stall_detect_s"].as<double>();
  x.tip_rate_hz = t["rate_hz"].as<double>();
  x.tip_latency_s = t["latency_s"].as<double>();
  x.tip_noise_mm = t["noise_mm"].as<double>();
  x.tip_direction_noise_rad = t["direction_noise_rad"].as<double>();
  x.seed = m.seed = e["seed"].as<std::uint64_t>();
  s.emulator_sched_fifo_priority = e["sched_fifo_priority"].as<int>();
  if (m.device.min_speed_um_per_s >= m.device.max_speed_um_per_s)
    v.fail(lookup(root, "emulator.device.min_speed_mm_per_s"), "emulator.device.min_speed_mm_per_s",
           "must be below emulator.device.max_speed_mm_per_s");
  const std::string faults = e["faults"] ? e["faults"].as<std::string>() : "";
  std::mt19937_64 random(m.seed);
  std::size_t begin = 0;
  while (begin <= faults.size()) {
    std::size_t end = faults.find(',', begin);
    if (end == std::string::npos) end = faults.size();
    std::string one = faults.substr(begin, end - begin);
    one.erase(0, one.find_first_not_of(" \t"));
    one.erase(one.find_last_not_of(" \t") + 1);
    if (!one.empty()) {
      try {
        m.faults.push_back(parseFault(one, random));
      } catch (const FaultSpecError& error) {
        v.fail(lookup(root, "emulator.faults"), "emulator.faults", error.what());
      }
    }
    begin = end + 1;
  }
}

void readSafetyOutputsAndPaper(const YAML::Node& resolved, Scenario& s) {
  const YAML::Node safety = resolved["safety"];
  s.safety.max_tension_N = safety["max_tension_N"].as<double>();
  s.safety.max_insertion_speed_mm_per_s = safety["max_insertion_speed_mm_per_s"].as<double>();
  s.safety.min_insertion_speed_mm_per_s = safety["min_insertion_speed_mm_per_s"].as<double>();
  s.safety.max_depth_mm = safety["max_depth_mm"].as<double>();
  s.safety.controller_deadline_s = safety["controller_deadline_s"].as<double>();
  s.safety.max_insertion_force_N = safety["max_insertion_force_N"].as<double>();
  s.safety.max_solver_failure_fraction = safety["max_solver_failure_fraction"].as<double>();
  s.safety.max_tension_rate_N_per_s = safety["max_tension_rate_N_per_s"].as<double>();
  s.safety.workspace_min_mm = vector3(safety["workspace_min_mm"]);
  s.safety.workspace_max_mm = vector3(safety["workspace_max_mm"]);
  s.safety.tension_tolerance_N = safety["tension_tolerance_N"].as<double>();
  s.safety.tension_disagreement_s = safety["tension_disagreement_s"].as<double>();
  s.safety.max_consecutive_overruns = safety["max_consecutive_overruns"].as<int>();
  s.safety.command_lifetime_periods = safety["command_lifetime_periods"].as<double>();
  const YAML::Node realtime = resolved["realtime"];
  s.wall_clock_pacing = realtime["pacing"].as<std::string>() == "wall_clock";
  s.sched_fifo_priority = realtime["sched_fifo_priority"].as<int>();
  s.lock_memory = realtime["lock_memory"].as<bool>();
  s.plots = resolved["outputs"]["plots"].as<bool>();
  s.video = resolved["outputs"]["video"].as<bool>();
  s.shape_every_steps = resolved["outputs"]["shape_every_steps"].as<int>();
  s.max_shape_points = resolved["outputs"]["max_shape_points"].as<long>();
  if (const YAML::Node paper = resolved["paper"]) {
    if (paper["final_error_mm"]) s.paper_final_error_mm = paper["final_error_mm"].as<double>();
    if (paper["max_error_mm"]) s.paper_max_error_mm = paper["max_error_mm"].as<double>();
    if (paper["figure"]) s.paper_figure = paper["figure"].as<std::string>();
  }
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error(joinLines(problems)), problems_(std::move(problems)) {}

std::string emitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << node;
  return std::string(out.c_str()) + "\n";
}

Scenario loadScenario(const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node root = parseScenarioFile(file);
  ScenarioValidator v(file, applyOverrides(root, overrides));

  // The plugins decide which keys their sections hold.
  const YAML::Node mode_node = lookup(root, "mode");
  const std::string mode_given = mode_node && mode_node.IsScalar() ? mode_node.Scalar() : "closed_loop";
  const bool closed_loop_given = mode_given == "closed_loop";
  const NamedPlugin plant = namedPlugin(root, "plant.driver", "geometric", PluginKind::driver, v, true);
  const NamedPlugin controller =
      namedPlugin(root, "controller.plugin", "bilinear_mpc", PluginKind::controller, v, closed_loop_given);
  if (!v.problems.empty()) throw ScenarioError(v.problems);
  std::map<std::string, std::string> notes;
  const ScenarioSchema schema = scenarioSchemaFor(plant, controller, notes);
  v.walk(root, "", schema, notes);
  if (!v.problems.empty()) throw ScenarioError(v.problems);

  YAML::Node resolved = resolve(root, schema, v);
  if (!v.problems.empty()) throw ScenarioError(v.problems);
  checkHostConsistency(root, resolved, schema, v, file);
  if (!v.problems.empty()) throw ScenarioError(v.problems);

  const double ts = resolved["sample_time_s"].as<double>();
  const std::string mode = resolved["mode"].as<std::string>();
  const bool open_loop = mode == "open_loop", closed_loop = mode == "closed_loop";
  Scenario s;
  s.source_file = file;
  s.mode = mode;
  s.sample_time_s = ts;
  s.plant_driver = plant.name;
  s.plant_config = configurationOf(resolved["plant"], plant.info->keys, ts);
  checkPluginAccepts(plant, "plant", root, v, [&] { loadDriverPlugin(plant.name, s.plant_config); });
  if (open_loop) checkCompareMapping(resolved, root, v);
  if (closed_loop) {
    s.controller_plugin = controller.name;
    s.controller_config = configurationOf(resolved["controller"], controller.info->keys, ts);
    checkPluginAccepts(controller, "controller", root, v, [&] {
      const auto instance = loadControllerPlugin(controller.name, s.controller_config);
      if (auto problem = timingProblem(instance->timing(), ts)) throw std::runtime_error(*problem);
    });
  }
  if (!v.problems.empty()) throw ScenarioError(v.problems);

  if (open_loop) readOpenLoopProfile(resolved, root, v, s);
  if (closed_loop) readReference(resolved, root, v, s);
  s.name = resolved["name"].as<std::string>();
  s.description = resolved["description"].as<std::string>();
  s.steps = resolved["steps"].as<int>();
  if (closed_loop) readSensor(resolved["sensor"], root, v, s);
  readEmulator(resolved, root, v, s);
  if (!v.problems.empty()) throw ScenarioError(v.problems);
  readSafetyOutputsAndPaper(resolved, s);
  try {
    SafetyLimiter check(s.safety);
  } catch (const std::invalid_argument& e) {
    v.fail(lookup(root, "safety"), "safety", e.what());
    throw ScenarioError(v.problems);
  }
  s.resolved = resolved;
  return s;
}

}  // namespace stylet
