#include "apps/scenario/scenario_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace stylet {
namespace {

std::string formatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.15g", v);
  return buffer;
}

}  // namespace

ScenarioSchema::ScenarioSchema(std::vector<KeySpec> keys) : keys_(std::move(keys)) {}

const KeySpec* ScenarioSchema::find(const std::string& path) const {
  for (const KeySpec& spec : keys_) {
    if (spec.path == path) return &spec;
  }
  return nullptr;
}

bool ScenarioSchema::isSection(const std::string& path) const {
  const std::string prefix = path + ".";
  for (const KeySpec& spec : keys_) {
    if (spec.path.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::vector<std::string> ScenarioSchema::sectionKeys(const std::string& section) const {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> keys;
  for (const KeySpec& spec : keys_) {
    if (spec.path.rfind(prefix, 0) != 0) continue;
    const std::string rest = spec.path.substr(prefix.size());
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), first) == keys.end()) keys.push_back(first);
  }
  return keys;
}

std::string describeExpected(const KeySpec& spec) {
  std::string range;
  if (std::isfinite(spec.minimum))
    range += (spec.minimum_exclusive ? " > " : " >= ") + formatNumber(spec.minimum);
  if (std::isfinite(spec.maximum))
    range += std::string(range.empty() ? "" : " and") + (spec.maximum_exclusive ? " < " : " <= ") +
             formatNumber(spec.maximum);
  std::string text;
  switch (spec.kind) {
    case ValueKind::number:
      text = "a finite number" + range;
      break;
    case ValueKind::integer:
      text = "an integer" + range;
      break;
    case ValueKind::text:
      text = "a string";
      break;
    case ValueKind::boolean:
      text = "true or false";
      break;
    case ValueKind::choice: {
      text = "one of";
      for (std::size_t i = 0; i < spec.choices.size(); ++i) text += (i ? ", " : " ") + spec.choices[i];
      break;
    }
    case ValueKind::vector2:
      text = "a list of 2 finite numbers" + (range.empty() ? "" : " each" + range);
      break;
    case ValueKind::vector3:
      text = "a list of 3 finite numbers" + (range.empty() ? "" : " each" + range);
      break;
    case ValueKind::number_or_vector3:
      text = "a finite number or a list of 3" + (range.empty() ? "" : ", each" + range);
      break;
    case ValueKind::point_list:
      text = "a list of " + spec.row_meaning;
      break;
    case ValueKind::number_list:
      text = "a list of finite numbers" + (range.empty() ? "" : " each" + range);
      break;
    case ValueKind::file:
      text = "a file path";
      break;
  }
  if (!spec.unit.empty()) text += " (" + spec.unit + ")";
  return text;
}

std::string schemaMarkdown(const std::vector<KeySpec>& keys) {
  std::ostringstream out;
  out << "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n";
  for (const KeySpec& spec : keys) {
    std::string type = describeExpected(spec);
    if (!spec.unit.empty()) type = type.substr(0, type.rfind(" ("));
    std::string default_text =
        spec.required ? "required" : (spec.default_yaml.empty() ? "none" : spec.default_yaml);
    std::string doc = spec.doc;
    if (!spec.only_when_key.empty()) {
      doc += " Only with " + spec.only_when_key + ":";
      for (std::size_t i = 0; i < spec.only_when_values.size(); ++i)
        doc += (i ? ", " : " ") + spec.only_when_values[i];
      doc += ".";
    }
    out << "| `" << spec.path << "` | " << type << " | " << (spec.unit.empty() ? "-" : spec.unit) << " | `"
        << default_text << "` | " << doc << " |\n";
  }
  return out.str();
}

}  // namespace stylet
