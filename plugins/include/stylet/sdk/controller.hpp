#pragma once
/// @file
/// stylet::sdk::Controller: what a controller plugin implements (its timing, reset and update; what the host
/// enforces and what it sent, where the controller wants to know).

#include <stylet/plugin_api.h>

#include <cstdint>

namespace stylet::sdk {

struct ControllerTiming {
  uint32_t preview_length = 1;
  double prediction_step_s = 0.0;  ///< > 0
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerTiming timing() const = 0;
  /// The limits the host enforces on every command (after the plant started, before reset()).
  virtual void setLimits(const stylet_actuation_limits& /*limits*/) {}
  virtual void reset() {}
  /// The command the host sent after update(): clamped, or the previous one held when update() was late.
  virtual void commandSent(const stylet_command& /*command*/) {}
  /// preview: timing().preview_length points, 3 doubles each. command and report come zeroed.
  virtual void update(const stylet_measurement& measurement, const double* preview_mm, uint32_t preview_count,
                      stylet_command& command, stylet_controller_report& report) = 0;
};

}  // namespace stylet::sdk
