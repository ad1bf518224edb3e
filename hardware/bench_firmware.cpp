#include "hardware/bench_firmware.hpp"

#include <algorithm>

namespace stylet {
namespace {

// Sequence a is newer than b modulo 2^16 when it lies within half the range ahead.
bool newer(std::uint16_t a, std::uint16_t b) {
  const auto ahead = static_cast<std::uint16_t>(a - b);
  return ahead != 0 && ahead < 0x8000u;
}

std::string describe(std::uint32_t faults) {
  char text[160];
  sbp_describe_faults(faults, text, sizeof(text));
  return text;
}

}  // namespace

BenchFirmware::BenchFirmware(const BenchDeviceDescription& description, BenchActuators& actuators, Send send,
                             FirmwareEventSink events)
    : description_(description), actuators_(actuators), send_(std::move(send)), events_(std::move(events)) {
  sbp_decoder_init(&decoder_);
  actuators_.safeStop(0);
}

void BenchFirmware::send(const sbp_frame& frame) {
  std::uint8_t bytes[SBP_MAX_FRAME];
  const std::size_t size = sbp_encode(&frame, bytes, sizeof(bytes));
  if (size > 0) send_(bytes, size);
}

void BenchFirmware::latch(std::uint32_t fault, std::uint64_t now_us, const std::string& why) {
  const bool was_safe = faults_ != 0 || !enabled_;
  faults_ |= fault;
  enabled_ = false;
  has_command_ = false;
  actuators_.safeStop(now_us);
  if (events_)
    events_(now_us, why + ": " + describe(fault) + " latched" +
                        (was_safe ? "" : "; tensions released, stage stopped"));
}

void BenchFirmware::receive(const std::uint8_t* data, std::size_t size, std::uint64_t now_us) {
  sbp_frame frame;
  for (;;) {
    const sbp_decode_result result = sbp_decode(&decoder_, &data, &size, &frame);
    if (result == SBP_DECODE_NONE) break;
    if (result == SBP_DECODE_FRAME) handle(frame, now_us);
  }
}

void BenchFirmware::acknowledge(const sbp_frame& frame, std::uint8_t result) {
  if (frame.type == SBP_COMMAND && result != SBP_ACK_ACCEPTED) ++commands_refused_;
  const sbp_ack ack{frame.sequence, frame.type, result};
  sbp_frame out;
  sbp_make_ack(&out, sequence_++, &ack);
  send(out);
}

void BenchFirmware::handle(const sbp_frame& frame, std::uint64_t now_us) {
  if (!sbp_known_type(frame.type)) return;  // a newer host's message: ignored
  last_host_frame_us_ = now_us;             // any valid frame feeds the watchdog
  switch (frame.type) {
    case SBP_HELLO: {
      sbp_hello hello{};
      if (sbp_read_hello(&frame, &hello) != 0) return;
      ++hellos_received_;
      // A new session: whatever the last host was doing is over, and its command numbering with it.
      has_applied_ = false;
      if (enabled_) {
        enabled_ = false;
        has_command_ = false;
        actuators_.safeStop(now_us);
        if (events_) events_(now_us, "new session while enabled: tensions released, stage stopped, disabled");
      }
      const sbp_device_info info{SBP_PROTOCOL_VERSION,
                                 description_.firmware_version,
                                 hello.host_session,
                                 1,
                                 description_.max_tension_mN,
                                 description_.max_speed_um_per_s,
                                 description_.min_speed_um_per_s,
                                 description_.max_depth_um,
                                 description_.watchdog_ms,
                                 description_.state_period_ms,
                                 description_.max_tension_rate_mN_per_s};
      sbp_frame out;
      sbp_make_device_info(&out, sequence_++, &info);
      send(out);
      return;
    }
    case SBP_COMMAND:
      handleCommand(frame, now_us);
      return;
    case SBP_ENABLE:
      if (faults_ != 0) {
        acknowledge(frame, SBP_ACK_REFUSED_FAULT);
        return;
      }
      enabled_ = true;
      has_command_ = false;
      acknowledge(frame, SBP_ACK_ACCEPTED);
      return;
    case SBP_DISABLE:
      enabled_ = false;
      has_command_ = false;
      actuators_.safeStop(now_us);
      acknowledge(frame, SBP_ACK_ACCEPTED);
      return;
    case SBP_ESTOP:
      acknowledge(frame, SBP_ACK_ACCEPTED);
      latch(SBP_FAULT_ESTOP, now_us, "e-stop from the host");
      return;
    case SBP_REARM:
      if (events_ && faults_ != 0) events_(now_us, "re-armed: " + describe(faults_) + " cleared");
      faults_ = 0;
      acknowledge(frame, SBP_ACK_ACCEPTED);
      return;
    default:
      return;  // HEARTBEAT: fed the watchdog; DEVICE_INFO, STATE, ACK are not for a device
  }
}

void BenchFirmware::handleCommand(const sbp_frame& frame, std::uint64_t now_us) {
  sbp_command command{};
  if (sbp_read_command(&frame, &command) != 0) return;
  if (faults_ != 0) return acknowledge(frame, SBP_ACK_REFUSED_FAULT);
  if (!enabled_) return acknowledge(frame, SBP_ACK_REFUSED_DISABLED);
  if (has_applied_ && !newer(frame.sequence, last_applied_)) return acknowledge(frame, SBP_ACK_REFUSED_STALE);
  if (command.valid_until_us <= now_us) return acknowledge(frame, SBP_ACK_REFUSED_STALE);
  if (command.valid_until_us - now_us > SBP_MAX_COMMAND_VALIDITY_US)
    return acknowledge(frame, SBP_ACK_REFUSED_LIMIT);
  bool within = command.insertion_speed_um_per_s <= description_.max_speed_um_per_s &&
                command.insertion_speed_um_per_s >= description_.min_speed_um_per_s;
  for (int i = 0; i < 3; ++i)
    within = within && command.tension_mN[i] >= 0 &&
             static_cast<std::uint32_t>(command.tension_mN[i]) <= description_.max_tension_mN;
  if (!within) return acknowledge(frame, SBP_ACK_REFUSED_LIMIT);
  ActuatorSetpoint setpoint;
  setpoint.insertion_speed_um_per_s = command.insertion_speed_um_per_s;
  for (int i = 0; i < 3; ++i) setpoint.tension_mN[i] = command.tension_mN[i];
  actuators_.apply(setpoint, now_us);
  last_applied_ = frame.sequence;
  has_applied_ = true;
  has_command_ = true;
  valid_until_us_ = command.valid_until_us;
  ++commands_applied_;
  acknowledge(frame, SBP_ACK_ACCEPTED);
}

void BenchFirmware::tick(std::uint64_t now_us) {
  if (enabled_ && now_us > last_host_frame_us_ + 1000ull * description_.watchdog_ms)
    latch(SBP_FAULT_WATCHDOG, now_us,
          "no frame from the host for " + std::to_string(description_.watchdog_ms) + " ms");
  if (enabled_ && has_command_ && now_us > valid_until_us_)
    latch(SBP_FAULT_COMMAND_EXPIRED, now_us, "the last command expired without a newer one");
  const ActuatorReadings readings = actuators_.read();
  if (readings.faults != 0 && (readings.faults & ~faults_) != 0)
    latch(readings.faults, now_us, "the actuators report a fault");
  if (readings.stage_position_um > description_.max_depth_um && (faults_ & SBP_FAULT_DEPTH_LIMIT) == 0)
    latch(SBP_FAULT_DEPTH_LIMIT, now_us, "stage beyond its travel");
  bool tension_over = false;
  for (int i = 0; i < 3; ++i)
    tension_over =
        tension_over || readings.tension_mN[i] > static_cast<std::int32_t>(description_.max_tension_mN);
  if (tension_over && (faults_ & SBP_FAULT_TENSION_LIMIT) == 0)
    latch(SBP_FAULT_TENSION_LIMIT, now_us, "a load cell reads above the tension limit");
  if (now_us < next_state_us_) return;
  // On a fixed grid, as a hardware timer would: a late tick skips the slots it missed but keeps the phase,
  // and the state is stamped with its slot (when it was due), so a late send is seen as late, never as the
  // next slot's state arriving early.
  const std::uint64_t period_us = 1000ull * description_.state_period_ms;
  if (next_state_us_ == 0) next_state_us_ = now_us;
  const std::uint64_t slot_us = next_state_us_ + period_us * ((now_us - next_state_us_) / period_us);
  next_state_us_ = slot_us + period_us;
  sbp_frame out;
  if (state_frozen_) {  // the state task hung: the same message again
    sbp_make_state(&out, sequence_++, &frozen_state_);
    send(out);
    return;
  }
  sbp_state state{};
  const std::int64_t distorted_us = static_cast<std::int64_t>(slot_us) + clock_offset_us_;
  state.device_time_us = clock_stopped_ ? last_reported_time_us_
                                        : static_cast<std::uint64_t>(std::max<std::int64_t>(0, distorted_us));
  last_reported_time_us_ = state.device_time_us;
  state.state_counter = ++state_counter_;
  state.stage_position_um = readings.stage_position_um;
  state.stage_speed_um_per_s = readings.stage_speed_um_per_s;
  for (int i = 0; i < 3; ++i) {
    state.tension_mN[i] = readings.tension_mN[i];
    state.tip_um[i] = readings.tip_um[i];
    state.tip_direction_ppm[i] = readings.tip_direction_ppm[i];
  }
  state.measured = readings.measured;
  // The age on the undistorted clock, so that a clock fault moves the STATE's time but not the tip's age.
  if ((readings.measured & SBP_MEASURED_TIP_AGE) != 0)
    state.tip_age_us = static_cast<std::uint32_t>(
        std::min<std::uint64_t>(slot_us - std::min(slot_us, readings.tip_acquired_us), UINT32_MAX));
  state.insertion_force_mN = readings.insertion_force_mN;
  state.faults = faults_;
  state.enabled = enabled_ ? 1 : 0;
  state.applied_command_sequence = last_applied_;
  frozen_state_ = state;
  sbp_make_state(&out, sequence_++, &state);
  send(out);
}

}  // namespace stylet
