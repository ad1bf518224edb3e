#pragma once
/// @file
/// A host-side PlantDriver (a simulator of simulation/) as an SDK driver, for the shipped driver plugins:
/// the SDK glue supplies the lifecycle and checks, this forwards the calls and converts the data.

#include <memory>
#include <stylet/plugin_sdk.hpp>

#include "simulation/plant_driver.hpp"

namespace stylet {

class PlantDriverPlugin : public sdk::Driver {
 public:
  explicit PlantDriverPlugin(std::unique_ptr<PlantDriver> plant) : plant_(std::move(plant)) {}

  void reset() override;
  double clockS() const override { return clock_s_; }
  void read(stylet_measurement& measurement) override;
  void write(const stylet_command& command) override;
  void advance(double duration_s) override;
  void release() override { plant_->release(); }
  stylet_status shape(stylet_shape& shape) override;
  stylet_status articulatedTwist(double* twist_rad, uint32_t capacity, uint32_t* count) override;
  uint32_t appliedInputs() const override {
    const std::optional<AppliedInputs> inputs = plant_->appliedInputs();
    if (!inputs) return 0;
    return (inputs->virtual_inputs ? uint32_t{STYLET_APPLIES_VIRTUAL_INPUTS} : 0u) |
           (inputs->tensions ? uint32_t{STYLET_APPLIES_TENSIONS} : 0u);
  }

 private:
  std::unique_ptr<PlantDriver> plant_;
  double clock_s_ = 0.0;
  PlantShape shape_;  // reused between calls
};

/// The capabilities of a simulator that resets itself.
constexpr uint32_t kSimulatorCapabilities = STYLET_DRIVER_SIMULATED | STYLET_DRIVER_CAN_RESET;

}  // namespace stylet
