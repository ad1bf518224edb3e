#pragma once
/// @file
/// The tip sensors a scenario's `sensor.type` can name. Each is registered once (tip_sensor_registry.cpp,
/// one line) with its settings struct, which declares its own `sensor.*` keys beside its members (they apply
/// when sensor.type names it), and with how to check those settings and make the sensor for a run. The
/// loader, the key reference and the run know no sensor by name.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "apps/scenario/scenario_schema.hpp"
#include "simulation/tip_sensor.hpp"

namespace stylet {

/// A scenario's sensor, configured and checked: it makes the run's sensor.
class ConfiguredSensor {
 public:
  virtual ~ConfiguredSensor() = default;
  virtual std::unique_ptr<TipSensor> make() const = 0;
  /// A sensor without a valid reading for longer than this stops the run safely (infinity: never).
  virtual double maxLostS() const { return std::numeric_limits<double>::infinity(); }
  /// How long after the truth its readings reach the controller [s]; the key that sets it, if any.
  virtual double latencyS() const { return 0.0; }
  virtual std::string latencyKey() const { return {}; }
};

/// Receives a problem with a sensor's settings: the key (full path) and what is wrong.
using SensorProblem = std::function<void(const std::string& key, const std::string& what)>;

/// `sensor.type` (one of the registered names) and every sensor's own keys, in resolution order.
std::vector<KeySpec> tipSensorKeys();

/// The sensor a resolved closed-loop scenario names, its settings read from their keys and checked (each
/// problem reported, nullptr when there was one).
std::shared_ptr<const ConfiguredSensor> configureTipSensor(const YAML::Node& resolved,
                                                           const SensorProblem& problem);

/// The registered names, "ideal" first.
std::vector<std::string> tipSensorNames();

/// The registered sensors' keys whose default does not read back as their member's initialiser.
std::vector<std::string> tipSensorDefaultsThatDiffer();

}  // namespace stylet
