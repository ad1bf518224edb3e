#pragma once
/// @file
/// What the bench firmware drives and reads: the stage motor, three tendon actuators with load cells, and
/// (optionally) a tip tracker. Integers in the wire protocol's units (um, mN, us). The emulator implements it
/// over a simulated plant; a firmware over its motor drivers and ADCs.

#include <cstdint>

namespace stylet {

struct ActuatorSetpoint {
  std::int32_t insertion_speed_um_per_s = 0;
  std::int32_t tension_mN[3] = {0, 0, 0};
};

struct ActuatorReadings {
  std::int32_t stage_position_um = 0;  ///< encoder
  std::int32_t stage_speed_um_per_s = 0;
  std::int32_t tension_mN[3] = {0, 0, 0};  ///< load cells
  std::uint8_t measured = 0;               ///< SBP_MEASURED_* bits
  std::int32_t tip_um[3] = {0, 0, 0};
  std::int32_t tip_direction_ppm[3] = {0, 0, 1000000};
  /// When the tracker acquired the tip, on the device's clock (with SBP_MEASURED_TIP_AGE in measured).
  std::uint64_t tip_acquired_us = 0;
  std::int32_t insertion_force_mN = 0;
  std::uint32_t faults =
      0;  ///< faults the actuators detect themselves (SBP_FAULT_MOTOR_STALL, SBP_FAULT_SENSOR)
};

class BenchActuators {
 public:
  virtual ~BenchActuators() = default;
  /// Follow a new setpoint (the firmware has checked it against the device's limits) from now_us on the
  /// device's clock (a firmware's drives act at once; an emulator integrates its plant with it from then).
  virtual void apply(const ActuatorSetpoint& setpoint, std::uint64_t now_us) = 0;
  /// The safe state from now_us: tensions released, stage stopped.
  virtual void safeStop(std::uint64_t now_us) = 0;
  virtual ActuatorReadings read() = 0;
};

}  // namespace stylet
