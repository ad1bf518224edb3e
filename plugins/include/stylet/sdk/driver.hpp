#pragma once
/// @file
/// stylet::sdk::Driver: what a driver (plant) plugin implements; the glue runs the lifecycle around it.

#include <stylet/plugin_api.h>

#include "stylet/sdk/error.hpp"

namespace stylet::sdk {

/// A plant or device. The glue runs the lifecycle, checks command sequence numbers and expiry, and turns
/// every exception into the FAULT state with its reason; a driver implements only what it does.
class Driver {
 public:
  virtual ~Driver() = default;
  virtual void configure() {}
  virtual void activate() {}
  /// Leaving ACTIVE: by default the safe stop.
  virtual void deactivate() { release(); }
  virtual void cleanup() {}
  virtual void clearFault() {}
  /// Only for drivers declared with STYLET_DRIVER_CAN_RESET.
  virtual void reset() { throw Error(STYLET_NOT_SUPPORTED, "reset: not supported"); }
  /// The driver's clock [s], for command expiry.
  virtual double clockS() const = 0;
  /// Fill the measurement's values and valid_fields; the glue sets struct_size and the sequence numbers.
  virtual void read(stylet_measurement& measurement) = 0;
  virtual void write(const stylet_command& command) = 0;
  virtual void advance(double duration_s) = 0;
  virtual void release() = 0;
  virtual stylet_status shape(stylet_shape&) { return STYLET_NOT_SUPPORTED; }
  virtual stylet_status articulatedTwist(double*, uint32_t, uint32_t*) { return STYLET_NOT_SUPPORTED; }
  /// Hardware: the limits the device reported (fill the values; the glue sets struct_size).
  virtual stylet_status deviceLimits(stylet_device_limits&) { return STYLET_NOT_SUPPORTED; }
  /// STYLET_APPLIES_* bits: what this plant, as configured, applies of a command besides u_s (0: not said).
  virtual uint32_t appliedInputs() const { return 0; }
};

}  // namespace stylet::sdk
