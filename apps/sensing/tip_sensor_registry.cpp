#include "apps/sensing/tip_sensor_registry.hpp"

#include "apps/media/media_module.hpp"
#include "apps/scenario/settings_keys.hpp"
#include "sensing/gaussian_tip_sensor.hpp"
#include "sensing/ideal_tip_sensor.hpp"

namespace stylet {
namespace {

// One registered sensor, its settings struct erased.
struct SensorKind {
  std::string name, doc;
  std::function<std::vector<KeySpec>()> keys;
  std::function<std::vector<std::string>()> defaults_that_differ;
  std::function<std::shared_ptr<const ConfiguredSensor>(const YAML::Node&, const SensorProblem&)> configure;
};

template <typename Settings, typename Make>
class Configured final : public ConfiguredSensor {
 public:
  Configured(Settings settings, Make make, double max_lost_s, double latency_s, std::string latency_key)
      : settings_(std::move(settings)),
        make_(make),
        max_lost_s_(max_lost_s),
        latency_s_(latency_s),
        latency_key_(std::move(latency_key)) {}
  std::unique_ptr<TipSensor> make() const override { return make_(settings_); }
  double maxLostS() const override { return max_lost_s_; }
  double latencyS() const override { return latency_s_; }
  std::string latencyKey() const override { return latency_key_; }

 private:
  Settings settings_;
  Make make_;
  double max_lost_s_, latency_s_;
  std::string latency_key_;
};

// How long a sensor may go without a reading [s], and how late its readings are [s] with the key that sets
// it.
template <typename Settings>
struct SensorTiming {
  std::function<double(const Settings&)> max_lost_s;
  std::function<double(const Settings&)> latency_s;
  std::string latency_key;
};

// A sensor of `name`: its Settings declare the keys; `check` may report problems and adjust the settings
// (normalise a direction); `make` builds the sensor for a run; `timing` says how long it may go without a
// reading (none: no bound) and how late its readings are (none: at once).
template <typename Settings, typename Make, typename Check>
SensorKind sensorKind(std::string name, std::string doc, Make make, Check check,
                      SensorTiming<Settings> timing = {}) {
  auto keys =
      std::make_shared<const SettingsKeys<Settings>>("sensor", "sensor.type", std::vector<std::string>{name});
  SensorKind kind;
  kind.name = std::move(name);
  kind.doc = std::move(doc);
  kind.keys = [keys] { return keys->specs(); };
  kind.defaults_that_differ = [keys] { return keys->defaultsThatDiffer(); };
  kind.configure = [keys, make, check, timing](
                       const YAML::Node& resolved,
                       const SensorProblem& problem) -> std::shared_ptr<const ConfiguredSensor> {
    Settings settings = keys->read(resolved);
    if (!check(settings, problem)) return nullptr;
    const double lost_s =
        timing.max_lost_s ? timing.max_lost_s(settings) : std::numeric_limits<double>::infinity();
    const double latency_s = timing.latency_s ? timing.latency_s(settings) : 0.0;
    return std::make_shared<Configured<Settings, Make>>(std::move(settings), make, lost_s, latency_s,
                                                        timing.latency_key);
  };
  return kind;
}

struct IdealSensorSettings {
  template <typename Keys>
  static void declareKeys(Keys&) {}
};

const auto kNoCheck = [](auto&, const SensorProblem&) { return true; };

// Every sensor a scenario can name: one line each.
const std::vector<SensorKind>& sensorKinds() {
  static const std::vector<SensorKind> kinds = {
      sensorKind<IdealSensorSettings>(
          "ideal", "the truth", [](const IdealSensorSettings&) { return std::make_unique<IdealTipSensor>(); },
          kNoCheck),
      sensorKind<GaussianSensorSettings>(
          "gaussian", "the truth with Gaussian noise",
          [](const GaussianSensorSettings& s) { return std::make_unique<GaussianTipSensor>(s); }, kNoCheck),
      sensorKind<CameraSensorSettings>(
          "camera", "the bench camera (rendered frames and the tip tracker)",
          [](const CameraSensorSettings& s) { return mediaModule().make_camera_tip_sensor(s); },
          [](CameraSensorSettings& s, const SensorProblem& problem) {
            const MediaModule* media = nullptr;
            try {
              media = &mediaModule();
            } catch (const MediaModuleError& e) {
              problem("sensor.type", e.what());
              return false;
            }
            return media->check_camera_sensor_settings(s, problem);
          },
          {[](const CameraSensorSettings& s) { return s.max_lost_s; },
           [](const CameraSensorSettings& s) { return s.latency_frames / s.frame_rate_hz; },
           "sensor.latency_frames"}),
  };
  return kinds;
}

}  // namespace

std::vector<std::string> tipSensorNames() {
  std::vector<std::string> names;
  for (const SensorKind& kind : sensorKinds()) names.push_back(kind.name);
  return names;
}

std::vector<KeySpec> tipSensorKeys() {
  KeySpec type;
  type.path = "sensor.type";
  type.kind = ValueKind::choice;
  type.choices = tipSensorNames();
  type.default_yaml = sensorKinds().front().name;
  type.doc = "What the controller sees of the tip:";
  for (const SensorKind& kind : sensorKinds())
    type.doc +=
        std::string(kind.name == sensorKinds().front().name ? " " : "; ") + kind.name + ": " + kind.doc;
  type.doc += ".";
  type.only_when_key = "mode";
  type.only_when_values = {"closed_loop"};
  std::vector<KeySpec> keys = {type};
  for (const SensorKind& kind : sensorKinds())
    for (KeySpec& spec : kind.keys()) keys.push_back(std::move(spec));
  return keys;
}

std::shared_ptr<const ConfiguredSensor> configureTipSensor(const YAML::Node& resolved,
                                                           const SensorProblem& problem) {
  const YAML::Node type = resolved["sensor"]["type"];
  const std::string name = type ? type.as<std::string>() : sensorKinds().front().name;
  for (const SensorKind& kind : sensorKinds())
    if (kind.name == name) return kind.configure(resolved, problem);
  problem("sensor.type", "no sensor named " + name);
  return nullptr;
}

std::vector<std::string> tipSensorDefaultsThatDiffer() {
  std::vector<std::string> differ;
  for (const SensorKind& kind : sensorKinds())
    for (const std::string& path : kind.defaults_that_differ()) differ.push_back(path);
  return differ;
}

}  // namespace stylet
