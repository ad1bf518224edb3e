#pragma once
/// @file
/// A controller, seen from the host: measurement and reference preview in, command out.
/// update() throws ControllerError when the controller cannot give a usable command.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "anatomy/anatomy_scene.hpp"
#include "simulation/run_types.hpp"

namespace stylet {

class ControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a controller plans with: the host samples the reference preview at prediction_step_s.
struct ControllerTiming {
  int preview_length = 1;          ///< reference points update() reads: t_k, t_k + step, ...
  double prediction_step_s = 0.0;  ///< 0: the host's loop period
};

/// What the host enforces on every command it sends: the tighter of its safety limits and the device's.
struct ActuationLimits {
  double max_tension_N = 0.0;
  double max_tension_rate_N_per_s = 0.0;  ///< +inf: none
  double min_insertion_speed_mm_per_s = 0.0, max_insertion_speed_mm_per_s = 0.0;
};

class TipController {
 public:
  virtual ~TipController() = default;
  virtual ControllerTiming timing() const = 0;
  /// Once the plant has started (its device's limits are in), before reset(); a controller plans within them.
  virtual void setLimits(const ActuationLimits& /*limits*/) {}
  /// The organs at risk in the plant's frame (after setLimits, before reset()). Returns why the controller
  /// does not keep its distance from them, or nothing when it does.
  virtual std::optional<std::string> setObstacles(std::shared_ptr<const AnatomyScene> /*anatomy*/) {
    return "this controller does not keep a distance from organs at risk";
  }
  virtual void reset() = 0;
  /// The command the host sends after update(): clamped to the limits, or the previous one held when
  /// update() was late.
  virtual void commandSent(const Command& /*command*/) {}
  /// reference_preview_mm: timing().preview_length columns, prediction_step_s apart.
  virtual Command update(const Measurement& measurement, const Eigen::Matrix3Xd& reference_preview_mm,
                         ControllerReport& report) = 0;
};

}  // namespace stylet
