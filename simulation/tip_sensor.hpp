#pragma once
/// @file
/// What the controller sees of the tip. A tip sensor observes the plant's true measurement and, if it asks,
/// the plant's shape at a time, and returns its reading with the reading's latency and whether it is valid
/// (a camera may lose the tip). The sensors themselves are in sensing/.

#include <optional>

#include "simulation/plant_shape.hpp"
#include "simulation/run_types.hpp"

namespace stylet {

struct SensorReading {
  Measurement measurement;       ///< what the controller is given
  double latency_s = 0.0;        ///< how old the tip in it is at time_s
  bool valid = true;             ///< false: no usable reading this period (the host holds the last valid one)
  const char* status = "ideal";  ///< a short static text for the log, e.g. "tracked" or "lost: no needle"
  bool fresh = true;             ///< false: the same reading as last period (no new camera frame yet)
  /// The true tip when the reading was acquired, where the sensor knows it (simulated sensors): the reading's
  /// own error, without its latency.
  std::optional<Eigen::Vector3d> acquired_truth_mm;
};

class TipSensor {
 public:
  virtual ~TipSensor() = default;
  /// Back to the start of a run (seeds, buffers).
  virtual void reset() {}
  /// True if observe() needs the plant's shape; otherwise it gets an empty one.
  virtual bool needsShape() const { return false; }
  virtual SensorReading observe(const Measurement& truth, const PlantShape& shape, double time_s) = 0;
  /// The command the host applied, held from time_s (the plant's clock) until the next one: a sensor that
  /// estimates the tip from the model (sensing/model_tip_estimator) predicts with it; others ignore it.
  virtual void commandApplied(const Command& /*command*/, double /*time_s*/) {}
};

}  // namespace stylet
