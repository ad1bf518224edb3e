#pragma once
/// @file
/// The sensor of `sensor.type: ideal`: the plant's own measurement (a simulator's truth, a bench's tracker).

#include "simulation/tip_sensor.hpp"

namespace stylet {

/// Passes the plant's measurement through, as old as the plant says its tip is (0 for a simulator).
class IdealTipSensor final : public TipSensor {
 public:
  SensorReading observe(const Measurement& truth, const PlantShape&, double) override {
    return {truth, truth.tip_age_s, true, "ideal", true, truth.tip_position_mm};
  }
};

}  // namespace stylet
