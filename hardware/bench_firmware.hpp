#pragma once
/// @file
/// The device side of the bench protocol (docs/PROTOCOL.md), as a bench's microcontroller runs it: the
/// handshake, periodic state, acknowledged commands checked against the device's limits, sequence numbers,
/// command expiry, the 100 ms watchdog and latched faults. It uses only the C99 codec and BenchActuators, so
/// it is also the reference a firmware engineer can port. Time is the device's clock in microseconds.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "hardware/bench_actuators.hpp"
#include "stylet_bench_protocol.h"

namespace stylet {

struct BenchDeviceDescription {
  std::uint32_t firmware_version = (1u << 16) | (0u << 8) | 0u;
  std::uint32_t max_tension_mN = 10000;
  std::int32_t max_speed_um_per_s = 20000;
  std::int32_t min_speed_um_per_s = -5000;
  std::int32_t max_depth_um = 280000;
  std::uint16_t watchdog_ms = 100;
  std::uint16_t state_period_ms = 5;
  std::uint32_t max_tension_rate_mN_per_s = 200000;  ///< what the tension loops follow (the actuators')
};

/// One line per thing the firmware did on its own (watchdog, expiry, faults), for the emulator's log.
using FirmwareEventSink = std::function<void(std::uint64_t device_time_us, const std::string& event)>;

class BenchFirmware {
 public:
  using Send = std::function<void(const std::uint8_t* bytes, std::size_t size)>;
  BenchFirmware(const BenchDeviceDescription& description, BenchActuators& actuators, Send send,
                FirmwareEventSink events = {});

  /// Bytes from the host.
  void receive(const std::uint8_t* data, std::size_t size, std::uint64_t now_us);
  /// Watchdog, expiry, actuator faults and, when due, a STATE message. Call at least every millisecond.
  void tick(std::uint64_t now_us);

  std::uint32_t faults() const { return faults_; }
  bool enabled() const { return enabled_; }
  const sbp_decoder& decoder() const { return decoder_; }
  std::uint32_t commandsApplied() const { return commands_applied_; }
  std::uint32_t commandsRefused() const { return commands_refused_; }
  /// HELLOs received so far: a connection whose count has not moved has not begun a session.
  std::uint32_t hellosReceived() const { return hellos_received_; }
  /// When the next STATE is due (device clock), for a loop that sleeps until then.
  std::uint64_t nextStateDueUs() const { return next_state_us_; }
  /// Fault injection: STATE keeps its counter and device time (a firmware whose state task hangs).
  void freezeState(bool frozen) { state_frozen_ = frozen; }
  /// Fault injection on the device time STATE reports (its own timing is unaffected): held at its last value,
  /// or shifted by offset_us (negative: back).
  void distortClock(bool stopped, std::int64_t offset_us) {
    clock_stopped_ = stopped;
    clock_offset_us_ = offset_us;
  }

 private:
  void handle(const sbp_frame& frame, std::uint64_t now_us);
  void handleCommand(const sbp_frame& frame, std::uint64_t now_us);
  void acknowledge(const sbp_frame& frame, std::uint8_t result);
  void latch(std::uint32_t fault, std::uint64_t now_us, const std::string& why);
  void send(const sbp_frame& frame);

  BenchDeviceDescription description_;
  BenchActuators& actuators_;
  Send send_;
  FirmwareEventSink events_;
  sbp_decoder decoder_{};
  std::uint16_t sequence_ = 0, state_counter_ = 0, last_applied_ = 0;
  bool has_applied_ = false, enabled_ = false, has_command_ = false, state_frozen_ = false;
  std::uint32_t faults_ = 0, commands_applied_ = 0, commands_refused_ = 0, hellos_received_ = 0;
  std::uint64_t last_host_frame_us_ = 0, valid_until_us_ = 0, next_state_us_ = 0;
  sbp_state frozen_state_{};
  bool clock_stopped_ = false;
  std::int64_t clock_offset_us_ = 0;
  std::uint64_t last_reported_time_us_ = 0;
};

}  // namespace stylet
