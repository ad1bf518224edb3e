// Scenario loading: the file and its overrides are checked against the host's keys and the keys its plugins
// declare, every default is filled in, and the plugins are asked whether they accept their configuration,
// all before anything runs.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "apps/io/run_folder.hpp"
#include "apps/scenario/anatomy_loading.hpp"
#include "apps/scenario/host_scenario_keys.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "apps/scenario/scenario_validator.hpp"
#include "apps/scenario/yaml_tree.hpp"
#include "apps/sensing/tip_sensor_registry.hpp"
#include "common/strict_yaml.hpp"
#include "plugins/plugin_config.hpp"
#include "plugins/plugin_loader.hpp"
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
      assign(root, path, loadStrictYamlText(assignment.substr(eq + 1), "--set " + assignment + ": value"));
      overridden.insert(path);
    } catch (const StrictYamlError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    } catch (const YAML::Exception& e) {
      problems.push_back("--set " + assignment + ": " + e.msg);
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
      assign(resolved, spec.path, loadStrictYamlText(spec.default_yaml, spec.path + "'s default"));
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

// The host's keys plus the keys the scenario's plugins declare, and a note per plugin section.
ScenarioSchema scenarioSchemaFor(YAML::Node root, const NamedPlugin& plant, const NamedPlugin& controller,
                                 std::map<std::string, std::string>& notes, ScenarioValidator& v) {
  std::vector<KeySpec> keys = hostScenarioKeys();
  expandOrganKeys(root, keys, v);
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

// The checks of the host's settings that span keys or read files; the values themselves were filled from
// their keys (readHostSettings).
void checkOpenLoopProfile(const YAML::Node& root, ScenarioValidator& v, const Scenario& s) {
  try {
    OpenLoopProfile check(s.open_loop_profile);
  } catch (const std::exception& e) {
    v.fail(lookup(root, "open_loop.profile"), "open_loop.profile", e.what());
  }
}

void checkReference(const YAML::Node& resolved, const YAML::Node& root, ScenarioValidator& v, Scenario& s) {
  try {
    if (s.reference.type == ReferenceType::waypoints_csv)
      readWaypointsCsv(s.reference.file, s.reference.times_s, s.reference.points_mm);
    ReferenceTrajectory check(s.reference);  // polyline and table consistency
  } catch (const std::exception& e) {
    v.fail(lookup(root, "reference"), "reference", e.what());
    return;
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

// The emulator's faults are parsed here (with the emulator's seed for random times), so a misspelt fault is
// found with the scenario's other problems.
void checkEmulator(const YAML::Node& root, ScenarioValidator& v, Scenario& s) {
  EmulatorSettings& m = s.emulator;
  m.dynamics.seed = m.seed;
  if (m.device.min_speed_um_per_s >= m.device.max_speed_um_per_s)
    v.fail(lookup(root, "emulator.device.min_speed_mm_per_s"), "emulator.device.min_speed_mm_per_s",
           "must be below emulator.device.max_speed_mm_per_s");
  std::mt19937_64 random(m.seed);
  const std::string& faults = s.emulator_faults;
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

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error(joinLines(problems)), problems_(std::move(problems)) {}

std::string emitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << node;
  return std::string(out.c_str()) + "\n";
}

namespace {

// A reading that arrives only after the run is over, or later than the sensor may go without one, leaves
// the controller with the tip before t = 0: the run would "finish" having never seen the needle move.
void checkSensorLatency(const ConfiguredSensor& sensor, const YAML::Node& root, ScenarioValidator& v,
                        const Scenario& s) {
  const double latency_s = sensor.latencyS();
  if (!(latency_s > 0.0)) return;
  const std::string key = sensor.latencyKey();
  const YAML::Node node = lookup(root, key);
  const double run_s = s.steps * s.sample_time_s;
  std::ostringstream what;
  what.precision(6);
  if (latency_s >= run_s) {
    what << "a latency of " << latency_s << " s is not shorter than the run (" << run_s
         << " s): the controller would never see the tip move";
    v.fail(node ? node : lookup(root, "sensor"), key, what.str());
  } else if (latency_s > sensor.maxLostS()) {
    what << "a latency of " << latency_s << " s is longer than sensor.max_lost_s (" << sensor.maxLostS()
         << " s)";
    v.fail(node ? node : lookup(root, "sensor"), key, what.str());
  }
}

}  // namespace

Scenario loadScenario(const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node root = parseScenarioFile(file);
  ScenarioValidator v(file, applyOverrides(root, overrides));

  // The plugins decide which keys their sections hold.
  const YAML::Node mode_node = lookup(root, "mode");
  const std::string mode_given = mode_node && mode_node.IsScalar() ? mode_node.Scalar() : "closed_loop";
  const bool closed_loop_given = mode_given == "closed_loop";
  const Scenario defaults;
  const NamedPlugin plant =
      namedPlugin(root, "plant.driver", defaults.plant_driver, PluginKind::driver, v, true);
  const NamedPlugin controller = namedPlugin(root, "controller.plugin", defaults.controller_plugin,
                                             PluginKind::controller, v, closed_loop_given);
  if (!v.problems.empty()) throw ScenarioError(v.problems);
  std::map<std::string, std::string> notes;
  const ScenarioSchema schema = scenarioSchemaFor(root, plant, controller, notes, v);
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

  readHostSettings(resolved, s);
  s.source_file = file;
  if (open_loop) checkOpenLoopProfile(root, v, s);
  loadAnatomy(root, resolved, v, s);
  if (closed_loop) checkReference(resolved, root, v, s);
  if (closed_loop) {
    s.sensor = configureTipSensor(resolved, [&](const std::string& key, const std::string& what) {
      const YAML::Node node = lookup(root, key);
      v.fail(node ? node : lookup(root, "sensor"), key, what);
    });
    s.sensor_type = resolved["sensor"]["type"].as<std::string>();
    if (s.sensor) checkSensorLatency(*s.sensor, root, v, s);
  }
  checkEmulator(root, v, s);
  try {
    SafetyLimiter check(s.safety);
  } catch (const std::invalid_argument& e) {
    v.fail(lookup(root, "safety"), "safety", e.what());
  }
  if (!v.problems.empty()) throw ScenarioError(v.problems);
  s.resolved = resolved;
  return s;
}

}  // namespace stylet
