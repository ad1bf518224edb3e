// The keys the host itself reads: everything but the plugins' own sections, each declared by its settings
// struct beside its members.

#include "apps/scenario/host_scenario_keys.hpp"

#include <algorithm>

#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "apps/scenario/settings_keys.hpp"
#include "apps/sensing/tip_sensor_registry.hpp"

namespace stylet {
namespace {

const std::vector<std::string> kClosedLoop = {"closed_loop"};

const SettingsKeys<Scenario>& scenarioKeys() {
  static const SettingsKeys<Scenario> keys("");
  return keys;
}
const SettingsKeys<ReferenceSpec>& referenceKeys() {
  static const SettingsKeys<ReferenceSpec> keys("reference", "mode", kClosedLoop);
  return keys;
}
const SettingsKeys<TipEstimatorSettings>& estimatorKeys() {
  static const SettingsKeys<TipEstimatorSettings> keys("estimator", "mode", kClosedLoop);
  return keys;
}
const SettingsKeys<SafetyLimits>& safetyKeys() {
  static const SettingsKeys<SafetyLimits> keys("safety");
  return keys;
}
const SettingsKeys<EmulatorSettings>& emulatorKeys() {
  static const SettingsKeys<EmulatorSettings> keys("emulator");
  return keys;
}
const SettingsKeys<AnatomySettings>& anatomyKeys() {
  static const SettingsKeys<AnatomySettings> keys("anatomy");
  return keys;
}
// The organ keys as documented; the loader gives each organ of a scenario its own copy.
const SettingsKeys<OrganSettings>& organKeys() {
  static const SettingsKeys<OrganSettings> keys(kOrganSection + "." + kOrganKeyPlaceholder);
  return keys;
}
const SettingsKeys<CalibrationSettings>& calibrationKeys() {
  static const SettingsKeys<CalibrationSettings> keys("calibration", "mode", {"calibration"});
  return keys;
}

// Sections in the order they are resolved and documented; a key's condition comes before it.
int sectionRank(const std::string& path) {
  static const std::vector<std::string> order = {
      "",         "plant",    "controller", "reference",   "anatomy", "sensor",  "estimator", "safety",
      "realtime", "emulator", "open_loop",  "calibration", "compare", "outputs", "paper"};
  const std::size_t dot = path.find('.');
  const std::string section = dot == std::string::npos ? "" : path.substr(0, dot);
  const auto found = std::find(order.begin(), order.end(), section);
  return static_cast<int>(found - order.begin());
}

// A key two settings declare (sensor.seed: the Gaussian sensor's and the camera's) applies when either does.
void mergeSharedKeys(std::vector<KeySpec>& keys) {
  std::vector<KeySpec> merged;
  for (KeySpec& key : keys) {
    const auto same =
        std::find_if(merged.begin(), merged.end(), [&](const KeySpec& k) { return k.path == key.path; });
    if (same == merged.end()) {
      merged.push_back(std::move(key));
    } else if (same->only_when_key == key.only_when_key) {
      for (const auto& value : key.only_when_values) same->only_when_values.push_back(value);
    }
  }
  keys = std::move(merged);
}

// Every number gets a physically meaningful range from its unit, and every integer one that fits its type,
// unless the key sets its own (scenarios/README.md, "Ranges").
void applyPhysicalRanges(std::vector<KeySpec>& keys) {
  struct Range {
    const char* unit;
    double limit;
  };
  constexpr Range ranges[] = {{"mm", 1e5},  {"mm/s", 1e3}, {"s", 1e7},          {"N", 1e3},
                              {"rad", 1e3}, {"", 1e9},     {"s, mm/s, N", 1e7}, {"1/(mm N)", 1.0}};
  for (KeySpec& spec : keys) {
    if (spec.kind == ValueKind::integer) {
      spec.maximum = std::min(spec.maximum, 1e8);
      spec.minimum = std::max(spec.minimum, -1e8);
      continue;
    }
    if (spec.kind == ValueKind::text || spec.kind == ValueKind::choice || spec.kind == ValueKind::file ||
        spec.kind == ValueKind::boolean)
      continue;
    for (const Range& r : ranges) {
      if (spec.unit != r.unit) continue;
      if (!spec.allow_infinity) spec.maximum = std::min(spec.maximum, r.limit);
      spec.minimum = std::max(spec.minimum, -r.limit);
    }
  }
}

template <typename Keys>
void append(std::vector<KeySpec>& all, const Keys& keys) {
  for (KeySpec& spec : keys.specs()) all.push_back(std::move(spec));
}

}  // namespace

const std::vector<KeySpec>& hostScenarioKeys() {
  // Built once: every scenario load (a sweep's or a study's thousands of them) reads the same table.
  static const std::vector<KeySpec> keys = [] {
    std::vector<KeySpec> k;
    append(k, scenarioKeys());
    append(k, referenceKeys());
    append(k, anatomyKeys());
    append(k, organKeys());
    for (KeySpec& spec : tipSensorKeys()) k.push_back(std::move(spec));
    append(k, estimatorKeys());
    append(k, safetyKeys());
    append(k, emulatorKeys());
    append(k, calibrationKeys());
    for (KeySpec& spec : keySpecsOf(compareMappingKeys(), "compare.mapping", "mode", {"open_loop"}))
      k.push_back(std::move(spec));
    mergeSharedKeys(k);
    std::stable_sort(k.begin(), k.end(), [](const KeySpec& a, const KeySpec& b) {
      return sectionRank(a.path) < sectionRank(b.path);
    });
    applyPhysicalRanges(k);
    return k;
  }();
  return keys;
}

void readHostSettings(const YAML::Node& resolved, Scenario& s) {
  scenarioKeys().readInto(resolved, s);
  referenceKeys().readInto(resolved, s.reference);
  anatomyKeys().readInto(resolved, s.anatomy);
  estimatorKeys().readInto(resolved, s.estimator);
  safetyKeys().readInto(resolved, s.safety);
  emulatorKeys().readInto(resolved, s.emulator);
  calibrationKeys().readInto(resolved, s.calibration);
}

std::vector<std::string> hostDefaultsThatDiffer() {
  std::vector<std::string> differ;
  const auto add = [&](const auto& keys) {
    for (const std::string& path : keys.defaultsThatDiffer()) differ.push_back(path);
  };
  add(scenarioKeys());
  add(referenceKeys());
  add(anatomyKeys());
  add(organKeys());
  add(estimatorKeys());
  add(safetyKeys());
  add(emulatorKeys());
  add(calibrationKeys());
  for (const std::string& path : tipSensorDefaultsThatDiffer()) differ.push_back(path);
  return differ;
}

}  // namespace stylet
