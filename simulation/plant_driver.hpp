#pragma once
/// @file
/// A plant, seen from the host: a lifecycle (configure, activate, deactivate, cleanup, as ros2_control's
/// hardware components), then read a measurement, write a command, advance the plant's clock. The geometric
/// model, the multibody model and the bench hardware all stand behind this interface. Every call throws
/// PlantError when the plant fails, release() included: a failed safe stop is reported, never ignored.

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "simulation/plant_shape.hpp"
#include "simulation/run_types.hpp"

namespace stylet {

class PlantError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlantCapabilities {
  bool simulated = true;
  bool hardware = false;
  bool can_reset = true;      ///< reset() returns it to its initial state by itself
  bool needs_homing = false;  ///< a person must home it; the host never does
};

/// What a plant, as configured, does with a command besides the insertion speed (which it always applies).
struct AppliedInputs {
  bool virtual_inputs = false;  ///< the bending rates u_x, u_y
  bool tensions = false;        ///< the tendon tensions
};

/// The limits a device reports of itself; the host enforces the lower of these and its own.
struct DeviceLimits {
  double max_tension_N = 0.0;
  double max_insertion_speed_mm_per_s = 0.0, min_insertion_speed_mm_per_s = 0.0;
  double max_depth_mm = 0.0;
  double max_tension_rate_N_per_s = std::numeric_limits<double>::infinity();  ///< +inf: none said
};

class PlantDriver {
 public:
  virtual ~PlantDriver() = default;
  virtual PlantCapabilities capabilities() const { return {}; }
  /// Opens the device and checks it (unconfigured -> inactive).
  virtual void configure() {}
  /// Starts accepting commands (inactive -> active).
  virtual void activate() {}
  /// Stops accepting commands, in the safe state (active -> inactive).
  virtual void deactivate() { release(); }
  /// Closes the device (inactive -> unconfigured).
  virtual void cleanup() {}
  /// Leaves a latched fault (fault -> inactive). Only when a person asks for it (a re-arm).
  virtual void clearFault() {}
  /// Back to the initial state; the plant's clock restarts at 0 s. Only when capabilities().can_reset.
  virtual void reset() = 0;
  virtual Measurement readMeasurement() = 0;
  virtual void writeCommand(const Command& command) = 0;
  /// Simulators integrate duration_s; hardware waits until its clock has advanced by duration_s.
  virtual void advance(double duration_s) = 0;
  /// Safe stop: tensions released, insertion stopped.
  virtual void release() = 0;
  /// Fills shape (reusing its storage) and returns true if the plant knows its shape.
  virtual bool readShape(PlantShape& shape) {
    shape.clear();
    return false;
  }
  /// Twist [rad] of each link of the articulated section about its axis, relative to the shaft, if known.
  virtual std::vector<double> articulatedTwist() { return {}; }
  /// The device's own limits (hardware, after configure()), if it reports any.
  virtual std::optional<DeviceLimits> deviceLimits() { return std::nullopt; }
  /// What the plant applies of a command; nothing when it does not say (a plugin built before ABI 4.3).
  virtual std::optional<AppliedInputs> appliedInputs() const { return std::nullopt; }
};

}  // namespace stylet
