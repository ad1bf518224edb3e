#pragma once
/// @file
/// The bench emulator: the firmware (BenchFirmware) in front of emulated actuators over a simulated plant,
/// run in real time on the device's clock, with faults injected on the link, in the firmware and in the
/// actuators. The plant steps on its own thread every state period (absolute deadlines), so a slow plant step
/// never holds back a STATE, an ACK or the watchdog: the firmware's loop only does I/O and waits for what is
/// due.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hardware/bench_firmware.hpp"
#include "hardware/byte_link.hpp"
#include "hardware/emulated_actuators.hpp"
#include "hardware/fault_plan.hpp"

namespace stylet {

struct EmulatorSettings {
  BenchDeviceDescription device;
  ActuatorDynamics dynamics;
  std::vector<FaultEvent> faults;
  std::uint64_t seed = 1;  ///< link corruption
  std::string log_file;    ///< emulator.csv, a row per physics step, written as it goes; empty: none

  /// Its `emulator` keys (apps/scenario/settings_keys.hpp); defaults are the initialisers of the device's
  /// description (in its own units: mN, um/s, um) and of the actuators' dynamics.
  template <typename Keys>
  static void declareKeys(Keys& k) {
    const auto device = [](auto& s) -> auto& { return s.device; };
    const auto dynamics = [](auto& s) -> auto& { return s.dynamics; };
    k.integer(
         "device.max_tension_N", [=](auto& s) -> auto& { return device(s).max_tension_mN; }, "N",
         "The device's tension limit, reported in the handshake.", 1e3)
        .above(0);
    k.integer(
         "device.max_speed_mm_per_s", [=](auto& s) -> auto& { return device(s).max_speed_um_per_s; }, "mm/s",
         "The device's fastest insertion speed.", 1e3)
        .above(0);
    k.integer(
        "device.min_speed_mm_per_s", [=](auto& s) -> auto& { return device(s).min_speed_um_per_s; }, "mm/s",
        "The device's fastest retraction (negative).", 1e3);
    k.integer(
         "device.max_depth_mm", [=](auto& s) -> auto& { return device(s).max_depth_um; }, "mm",
         "The stage's travel.", 1e3)
        .above(0);
    k.integer(
         "device.watchdog_ms", [=](auto& s) -> auto& { return device(s).watchdog_ms; }, "ms",
         "No frame from the host this long: tensions released, stage stopped, fault latched.")
        .within(1, 60000);
    k.integer(
         "device.state_period_ms", [=](auto& s) -> auto& { return device(s).state_period_ms; }, "ms",
         "STATE every this long; also the emulated plant's step.")
        .within(1, 1000);
    k.integer(
         "device.max_tension_rate_N_per_s",
         [=](auto& s) -> auto& { return device(s).max_tension_rate_mN_per_s; }, "N/s",
         "The tension rate the device reports in the handshake (0: none); the host and the controller keep "
         "within it.",
         1e3)
        .atLeast(0)
        .atMost(1e6);
    const auto number = [&](const char* name, double ActuatorDynamics::*member, const char* unit,
                            const char* doc) {
      return k.number(
          name, [=](auto& s) -> auto& { return dynamics(s).*member; }, unit, doc);
    };
    using A = ActuatorDynamics;
    number("actuators.tension_bandwidth_hz", &A::tension_bandwidth_hz, "Hz",
           "Bandwidth of each tendon's closed tension loop (first order).")
        .above(0);
    number("actuators.tension_rate_limit_N_per_s", &A::tension_rate_limit_N_per_s, "N/s",
           "Fastest change of a tendon's tension.")
        .above(0);
    number("actuators.load_cell_noise_N", &A::load_cell_noise_N, "N",
           "Standard deviation of each load cell's reading.")
        .atLeast(0);
    number("actuators.load_cell_resolution_N", &A::load_cell_resolution_N, "N",
           "One load-cell count (0: none).")
        .atLeast(0);
    number("actuators.max_speed_mm_per_s", &A::max_speed_mm_per_s, "mm/s", "The stage motor's speed limit.")
        .above(0);
    number("actuators.encoder_resolution_mm", &A::encoder_resolution_mm, "mm",
           "One encoder count; the encoder sits on the motor, before the lead screw.")
        .atLeast(0);
    number("actuators.backlash_mm", &A::backlash_mm, "mm",
           "The lead screw's dead band between motor and stage.")
        .atLeast(0);
    number("actuators.stall_detect_s", &A::stall_detect_s, "s",
           "A motor commanded to move that does not, this long, is a stall (fault latched).")
        .above(0);
    number("tracker.rate_hz", &A::tip_rate_hz, "Hz",
           "The bench tracker's frame rate (0: the device reports no tip).")
        .atLeast(0);
    number("tracker.latency_s", &A::tip_latency_s, "s", "From a frame's acquisition to its tip in STATE.")
        .atLeast(0);
    number("tracker.noise_mm", &A::tip_noise_mm, "mm", "Standard deviation of the reported tip, per axis.")
        .atLeast(0);
    number("tracker.direction_noise_rad", &A::tip_direction_noise_rad, "rad",
           "Standard deviation of the reported direction, per axis.")
        .atLeast(0);
    k.integer("seed", &EmulatorSettings::seed, "",
              "Seed of the noise, the link corruption and random fault times.")
        .atLeast(0);
  }
};

/// Lines the emulator prints: faults injected, firmware events, sessions.
using EmulatorEvents = std::function<void(const std::string& line)>;

class BenchEmulator {
 public:
  /// plant: started and active, borrowed. Throws std::runtime_error when the log cannot be created.
  BenchEmulator(PlantDriver& plant, const EmulatorSettings& settings, EmulatorEvents events);
  ~BenchEmulator();

  /// Serves one connection until the host closes it, the link fails or stop() returns true; returns why it
  /// ended. The device keeps its state between connections (faults stay latched, nothing is reset). Throws
  /// PlantError when the plant fails.
  std::string serve(ByteLink& link, const std::function<bool()>& stop);
  /// Runs the device with no host connected (its watchdog and physics go on) for duration_s.
  void idle(double duration_s);
  /// HELLOs the device has received (from any host, over any link).
  std::uint32_t hellosReceived() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stylet
