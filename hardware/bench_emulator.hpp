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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stylet
