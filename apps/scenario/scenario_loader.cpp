// Scenario validation: every key is checked against the schema before anything runs.

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "apps/scenario/scenario.hpp"
#include "apps/scenario/scenario_schema.hpp"

namespace stylet {

namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

class Validator {
 public:
  Validator(std::string file, std::set<std::string> overridden)
      : file_(std::move(file)),
        folder_(std::filesystem::path(file_).parent_path()),
        overridden_(std::move(overridden)) {}

  std::vector<std::string> problems;

  void fail(const YAML::Node& node, const std::string& path, const std::string& message) {
    std::string where = file_;
    if (overridden_.count(path)) {
      where += ": --set " + path;
    } else if (node && node.Mark().line >= 0) {
      where += ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
    }
    problems.push_back(where + ": " + (path.empty() ? std::string("(top level)") : path) + ": " + message);
  }

  static std::string shown(const YAML::Node& node) {
    if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
    if (node.IsSequence()) return "a list of " + std::to_string(node.size());
    if (node.IsMap()) return "a mapping";
    return "nothing";
  }

  bool number(const YAML::Node& node, const KeySpec& spec, double& value) {
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<double>::decode(node, value)) return false;
    if (std::isnan(value) || (std::isinf(value) && !spec.allow_infinity)) return false;
    const bool above = spec.minimum_exclusive ? value > spec.minimum : value >= spec.minimum;
    return above && value <= spec.maximum;
  }

  bool numberList(const YAML::Node& node, const KeySpec& spec, std::size_t size) {
    if (!node.IsSequence() || node.size() != size) return false;
    double v = 0.0;
    for (std::size_t i = 0; i < size; ++i) {
      if (!number(node[i], spec, v)) return false;
    }
    return true;
  }

  bool checkValue(const YAML::Node& node, const KeySpec& spec) {
    double v = 0.0;
    switch (spec.kind) {
      case ValueKind::number:
        return number(node, spec, v);
      case ValueKind::integer: {
        long long i = 0;
        return node.IsScalar() && node.Tag() != "!" && YAML::convert<long long>::decode(node, i) &&
               static_cast<double>(i) >= spec.minimum && static_cast<double>(i) <= spec.maximum;
      }
      case ValueKind::text:
        return node.IsScalar();
      case ValueKind::boolean: {
        bool b = false;
        return node.IsScalar() && YAML::convert<bool>::decode(node, b);
      }
      case ValueKind::choice:
        return node.IsScalar() &&
               std::find(spec.choices.begin(), spec.choices.end(), node.Scalar()) != spec.choices.end();
      case ValueKind::vector2:
        return numberList(node, spec, 2);
      case ValueKind::vector3:
        return numberList(node, spec, 3);
      case ValueKind::number_or_vector3:
        return node.IsSequence() ? numberList(node, spec, 3) : number(node, spec, v);
      case ValueKind::point_list: {
        if (!node.IsSequence() || node.size() == 0) return false;
        KeySpec any = spec;
        for (std::size_t i = 0; i < node.size(); ++i) {
          if (!numberList(node[i], any, static_cast<std::size_t>(spec.row_width))) return false;
        }
        return true;
      }
      case ValueKind::number_list:
        return node.IsSequence() && node.size() > 0 && numberList(node, spec, node.size());
      case ValueKind::file:
        return node.IsScalar();
    }
    return false;
  }

  // Checks the user's tree against the schema: unknown keys, wrong types, out-of-range values.
  void walk(const YAML::Node& map, const std::string& section) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string path = section.empty() ? name : section + "." + name;
      const YAML::Node value = it->second;
      if (const KeySpec* spec = findKeySpec(path)) {
        if (!checkValue(value, *spec))
          fail(value, path, "expected " + describeExpected(*spec) + ", got " + shown(value));
      } else if (isSchemaSection(path)) {
        if (!value.IsMap()) {
          fail(value, path, "expected a mapping (section), got " + shown(value));
        } else {
          walk(value, path);
        }
      } else {
        std::string expected;
        for (const auto& k : sectionKeys(section)) expected += (expected.empty() ? "" : ", ") + k;
        fail(it->first, path, "unknown key; expected one of: " + expected);
      }
    }
  }

  // Makes a file path relative to the scenario's folder absolute, and checks it exists.
  void resolveFile(YAML::Node node, const std::string& path) {
    const std::string text = node.Scalar();
    if (text.empty()) return;
    std::filesystem::path p(text);
    if (p.is_relative()) p = folder_ / p;
    if (!std::filesystem::is_regular_file(p)) {
      fail(node, path, "file not found: " + p.string());
      return;
    }
    node = std::filesystem::absolute(p).lexically_normal().string();
  }

 private:
  std::string file_;
  std::filesystem::path folder_;
  std::set<std::string> overridden_;
};

YAML::Node lookup(const YAML::Node& root, const std::string& path) {
  std::stringstream parts(path);
  std::string part;
  std::vector<YAML::Node> chain{root};
  while (std::getline(parts, part, '.')) {
    const YAML::Node& parent = chain.back();
    if (!parent.IsMap() || !parent[part]) return YAML::Node(YAML::NodeType::Undefined);
    chain.push_back(parent[part]);
  }
  return chain.back();
}

void assign(YAML::Node root, const std::string& path, const YAML::Node& value) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node parent = chain.back();
    if (!parent[parts[i]] || !parent[parts[i]].IsMap()) parent[parts[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(parent[parts[i]]);
  }
  chain.back()[parts.back()] = value;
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ScenarioError({file + ": cannot open scenario file"});
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({file + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg});
  }
  if (!root.IsMap()) throw ScenarioError({file + ": expected a mapping of scenario keys at the top level"});

  std::set<std::string> overridden;
  std::vector<std::string> override_problems;
  for (const std::string& assignment : overrides) {
    const auto eq = assignment.find('=');
    const std::string path = assignment.substr(0, eq);
    if (eq == std::string::npos || !findKeySpec(path)) {
      override_problems.push_back("--set " + assignment + ": expected key.path=value with a known key");
      continue;
    }
    try {
      assign(root, path, YAML::Load(assignment.substr(eq + 1)));
      overridden.insert(path);
    } catch (const YAML::Exception& e) {
      override_problems.push_back("--set " + assignment + ": value is not valid YAML: " + e.msg);
    }
  }
  if (!override_problems.empty()) throw ScenarioError(override_problems);

  Validator v(file, overridden);
  v.walk(root, "");
  if (!v.problems.empty()) throw ScenarioError(v.problems);

  // Resolve: every applicable key, from the file or its default.
  YAML::Node resolved(YAML::NodeType::Map);
  for (const KeySpec& spec : scenarioSchema()) {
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
  if (!v.problems.empty()) throw ScenarioError(v.problems);

  const double ts = resolved["sample_time_s"].as<double>();
  const std::string mode = resolved["mode"].as<std::string>();
  const bool open_loop = mode == "open_loop", closed_loop = mode == "closed_loop";
  if (!resolved["name"]) resolved["name"] = std::filesystem::path(file).stem().string();
  if (closed_loop && !resolved["controller"]["sample_time_s"]) resolved["controller"]["sample_time_s"] = ts;
  if (!resolved["safety"]["controller_deadline_s"]) resolved["safety"]["controller_deadline_s"] = ts;
  if (lookup(root, "duration_s")) {
    if (lookup(root, "steps"))
      v.fail(lookup(root, "duration_s"), "duration_s", "give steps or duration_s, not both");
    const double steps = std::round(resolved["duration_s"].as<double>() / ts);
    if (steps < 1 || steps > 1e8)
      v.fail(lookup(root, "duration_s"), "duration_s", "gives fewer than 1 or more than 1e8 steps");
    resolved["steps"] = static_cast<long long>(steps);
  }
  for (const std::string section : {"controller", "safety"}) {
    if (!closed_loop && section == "controller") continue;
    const std::string lo = section + ".min_insertion_speed_mm_per_s",
                      hi = section + ".max_insertion_speed_mm_per_s";
    if (!(lookup(resolved, lo).as<double>() < lookup(resolved, hi).as<double>())) {
      v.fail(lookup(root, lo) ? lookup(root, lo) : lookup(root, hi), lo, "must be below " + hi);
    }
  }
  if (resolved["plant"]["initial_direction"] &&
      vector3(resolved["plant"]["initial_direction"]).norm() < 1e-9) {
    v.fail(lookup(root, "plant.initial_direction"), "plant.initial_direction", "must not be the zero vector");
  }
  for (const std::string path : {"plant.mapping.calibration_file", "controller.mapping.calibration_file",
                                 "compare.mapping.calibration_file", "reference.file"}) {
    if (YAML::Node node = lookup(resolved, path)) v.resolveFile(node, path);
  }
  if (!v.problems.empty()) throw ScenarioError(v.problems);

  Scenario s;
  s.source_file = file;
  s.mode = mode;
  if (open_loop) {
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
  } else if (closed_loop) {
    try {
      s.reference = referenceSpec(resolved["reference"]);
      ReferenceTrajectory check(s.reference);  // polyline and table consistency
    } catch (const std::exception& e) {
      v.fail(lookup(root, "reference"), "reference", e.what());
      throw ScenarioError(v.problems);
    }
  }
  s.name = resolved["name"].as<std::string>();
  s.description = resolved["description"].as<std::string>();
  s.sample_time_s = ts;
  s.steps = resolved["steps"].as<int>();
  s.plant_driver = resolved["plant"]["driver"].as<std::string>();
  s.plant_config_yaml = emitYaml(resolved["plant"]);
  if (closed_loop) {
    s.controller_plugin = resolved["controller"]["plugin"].as<std::string>();
    s.controller_config_yaml = emitYaml(resolved["controller"]);
    s.input_space = resolved["controller"]["input_space"].as<std::string>();
    s.reference_mode = resolved["controller"]["reference_mode"].as<std::string>();
  }
  const YAML::Node sensor = resolved["sensor"];
  if (closed_loop && sensor["type"].as<std::string>() == "gaussian") {
    s.sensor.position_noise_std_mm = sensor["position_noise_std_mm"].as<double>();
    s.sensor.direction_noise_std_rad = sensor["direction_noise_std_rad"].as<double>();
    s.sensor.seed = sensor["seed"].as<std::uint64_t>();
  }
  const YAML::Node safety = resolved["safety"];
  s.safety.max_tension_N = safety["max_tension_N"].as<double>();
  s.safety.max_insertion_speed_mm_per_s = safety["max_insertion_speed_mm_per_s"].as<double>();
  s.safety.min_insertion_speed_mm_per_s = safety["min_insertion_speed_mm_per_s"].as<double>();
  s.safety.max_depth_mm = safety["max_depth_mm"].as<double>();
  s.safety.controller_deadline_s = safety["controller_deadline_s"].as<double>();
  s.safety.max_insertion_force_N = safety["max_insertion_force_N"].as<double>();
  s.plots = resolved["outputs"]["plots"].as<bool>();
  s.shape_every_steps = resolved["outputs"]["shape_every_steps"].as<int>();
  if (resolved["paper"]) {
    if (resolved["paper"]["final_error_mm"])
      s.paper_final_error_mm = resolved["paper"]["final_error_mm"].as<double>();
    if (resolved["paper"]["max_error_mm"])
      s.paper_max_error_mm = resolved["paper"]["max_error_mm"].as<double>();
    if (resolved["paper"]["figure"]) s.paper_figure = resolved["paper"]["figure"].as<std::string>();
  }
  s.resolved = resolved;
  return s;
}

}  // namespace stylet
