#pragma once
/// @file
/// A plant, seen from the host: reset, read a measurement, write a command, advance the plant's clock.
/// The geometric model, the multibody model and the bench hardware all stand behind this interface.
/// Every call throws PlantError when the plant fails; release() must not throw.

#include <Eigen/Core>
#include <stdexcept>
#include <vector>

#include "simulation/run_types.hpp"

namespace stylet {

class PlantError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PlantDriver {
 public:
  virtual ~PlantDriver() = default;
  /// Back to the initial state; the plant's clock restarts at 0 s.
  virtual void reset() = 0;
  virtual Measurement readMeasurement() = 0;
  virtual void writeCommand(const Command& command) = 0;
  /// Simulators integrate duration_s; hardware waits until its clock has advanced by duration_s.
  virtual void advance(double duration_s) = 0;
  /// Safe stop: tensions released, insertion stopped.
  virtual void release() noexcept = 0;
  /// The stylet's centerline, tip last, if the plant knows it (empty otherwise).
  virtual std::vector<Eigen::Vector3d> centerline() { return {}; }
  /// Twist [rad] of each link of the articulated section about its axis, relative to the shaft, if known.
  virtual std::vector<double> articulatedTwist() { return {}; }
};

}  // namespace stylet
