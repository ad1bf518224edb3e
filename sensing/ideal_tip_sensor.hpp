#pragma once
/// @file
/// The sensor of `sensor.type: ideal`: the plant's own measurement.

#include "simulation/tip_sensor.hpp"

namespace stylet {

/// Passes the truth through, without delay.
class IdealTipSensor final : public TipSensor {
 public:
  SensorReading observe(const Measurement& truth, const PlantShape&, double) override {
    return {truth, 0.0, true, "ideal", true, truth.tip_position_mm};
  }
};

}  // namespace stylet
