#include "apps/scenario/scenario_validator.hpp"

#include <algorithm>
#include <cmath>

namespace stylet {

ScenarioValidator::ScenarioValidator(std::string file, std::set<std::string> overridden)
    : file_(std::move(file)),
      folder_(std::filesystem::path(file_).parent_path()),
      overridden_(std::move(overridden)) {}

void ScenarioValidator::fail(const YAML::Node& node, const std::string& path, const std::string& message) {
  std::string where = file_;
  if (overridden_.count(path)) {
    where += ": --set ";
    where += path;
  } else if (node && node.Mark().line >= 0) {
    where += ':';
    where += std::to_string(node.Mark().line + 1);
    where += ':';
    where += std::to_string(node.Mark().column + 1);
  }
  where += ": ";
  where += path.empty() ? std::string("(top level)") : path;
  where += ": ";
  where += message;
  problems.push_back(std::move(where));
}

std::string ScenarioValidator::shown(const YAML::Node& node) {
  if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

bool ScenarioValidator::number(const YAML::Node& node, const KeySpec& spec, double& value) const {
  if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<double>::decode(node, value)) return false;
  if (std::isnan(value) || (std::isinf(value) && !spec.allow_infinity)) return false;
  const bool above = spec.minimum_exclusive ? value > spec.minimum : value >= spec.minimum;
  const bool below = spec.maximum_exclusive ? value < spec.maximum : value <= spec.maximum;
  return above && below;
}

bool ScenarioValidator::numberList(const YAML::Node& node, const KeySpec& spec, std::size_t size) const {
  if (!node.IsSequence() || node.size() != size) return false;
  double v = 0.0;
  for (std::size_t i = 0; i < size; ++i) {
    if (!number(node[i], spec, v)) return false;
  }
  return true;
}

bool ScenarioValidator::checkValue(const YAML::Node& node, const KeySpec& spec) const {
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
      for (std::size_t i = 0; i < node.size(); ++i) {
        if (!numberList(node[i], spec, static_cast<std::size_t>(spec.row_width))) return false;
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

void ScenarioValidator::walk(const YAML::Node& map, const std::string& section, const ScenarioSchema& schema,
                             const std::map<std::string, std::string>& section_notes) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string name = it->first.Scalar();
    const std::string path = section.empty() ? name : section + "." + name;
    const YAML::Node value = it->second;
    if (const KeySpec* spec = schema.find(path)) {
      if (!checkValue(value, *spec))
        fail(value, path, "expected " + describeExpected(*spec) + ", got " + shown(value));
    } else if (schema.isSection(path)) {
      if (!value.IsMap()) {
        fail(value, path, "expected a mapping (section), got " + shown(value));
      } else {
        walk(value, path, schema, section_notes);
      }
    } else {
      std::string expected;
      for (const auto& k : schema.sectionKeys(section)) expected += (expected.empty() ? "" : ", ") + k;
      const std::string top = section.substr(0, section.find('.'));
      const auto note = section_notes.find(top);
      std::string message = "unknown key";
      if (note != section_notes.end()) message += " for " + note->second;
      message += "; expected one of: ";
      message += expected;
      fail(it->first, path, message);
    }
  }
}

void ScenarioValidator::resolveFile(YAML::Node node, const std::string& path) {
  const std::string text = node.Scalar();
  if (text.empty()) return;
  std::filesystem::path p(text);
  if (p.is_relative()) p = folder_ / p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    fail(node, path, "file not found: " + p.string());
    return;
  }
  node = std::filesystem::absolute(p).lexically_normal().string();
}

}  // namespace stylet
