#pragma once
/// @file
/// stylet::sdk::Controller: what a controller plugin implements (its timing, reset and update; what the host
/// enforces and what it sent, where the controller wants to know).

#include <stylet/plugin_api.h>

#include <cstdint>
#include <string>
#include <vector>

#include "stylet/sdk/error.hpp"

namespace stylet::sdk {

/// An organ at risk (stylet_obstacle): its name, the distance to keep, and its signed distance as the host
/// evaluates it.
struct Obstacle {
  std::string name;
  double required_clearance_mm = 0.0;
  stylet_status (*signed_distance)(const void*, const double*, double*, double*) = nullptr;
  const void* context = nullptr;
  /// The signed distance [mm] of point_mm and its gradient. Throws Error when the host refuses the point.
  double distance(const double point_mm[3], double gradient[3]) const {
    double d = 0.0;
    if (signed_distance(context, point_mm, &d, gradient) != STYLET_OK)
      throw Error(STYLET_INVALID_INPUT, "the host could not measure the distance from " + name);
    return d;
  }
};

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
  /// The organs at risk of the run (before reset()). Throw Error(STYLET_NOT_SUPPORTED, why) to decline.
  virtual void setObstacles(const std::vector<Obstacle>& /*obstacles*/) {
    throw Error(STYLET_NOT_SUPPORTED, "this controller does not keep a distance from organs at risk");
  }
  virtual void reset() {}
  /// The command the host sent after update(): clamped, or the previous one held when update() was late.
  virtual void commandSent(const stylet_command& /*command*/) {}
  /// preview: timing().preview_length points, 3 doubles each. command and report come zeroed.
  virtual void update(const stylet_measurement& measurement, const double* preview_mm, uint32_t preview_count,
                      stylet_command& command, stylet_controller_report& report) = 0;
};

}  // namespace stylet::sdk
