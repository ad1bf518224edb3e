#include "hardware/emulated_actuators.hpp"

#include <algorithm>
#include <cmath>

#include "stylet_bench_protocol.h"

namespace stylet {
namespace {

std::int32_t quantised(double value, double resolution) {
  const double counts = resolution > 0.0 ? std::round(value / resolution) * resolution : value;
  return static_cast<std::int32_t>(std::lround(counts * 1000.0));
}

}  // namespace

EmulatedActuators::EmulatedActuators(PlantDriver& plant, const ActuatorDynamics& dynamics)
    : plant_(plant), dynamics_(dynamics), random_(dynamics.seed) {
  last_ = plant_.readMeasurement();
  plant_time_s_ = last_.time_s;
  truth_.stage_position_mm = truth_.motor_position_mm = last_.stage_position_mm;
}

void EmulatedActuators::apply(const ActuatorSetpoint& setpoint, std::uint64_t now_us) {
  // Bounded: a plant thread that no longer steps would otherwise let them pile up (the newest is kept).
  if (pending_.size() >= 4096) pending_.pop_front();
  pending_.push_back({1e-6 * double(now_us), setpoint});
}

// At once, never deferred: a plant behind real time (a sanitized build) would otherwise hold the release
// back.
void EmulatedActuators::safeStop(std::uint64_t) {
  pending_.clear();
  setpoint_ = ActuatorSetpoint{};
}

void EmulatedActuators::stickLoadCell(int tendon, bool stuck) {
  const int i = std::clamp(tendon, 0, 2);
  if (stuck && !stuck_[i]) stuck_reading_mN_[i] = read().tension_mN[i];
  stuck_[i] = stuck;
}

void EmulatedActuators::setTensionGain(double gain) { tension_gain_ = gain; }

void EmulatedActuators::stallMotor(bool stalled) { motor_stalled_ = stalled; }

void EmulatedActuators::loseTracker(bool lost) { tracker_lost_ = lost; }

void EmulatedActuators::step(double dt_s) {
  plant_.writeCommand(beginStep(dt_s));
  plant_.advance(dt_s);
  finishStep(plant_.readMeasurement());
}

void EmulatedActuators::advanceActuators(double duration_s) {
  if (!(duration_s > 0.0)) return;
  ActuatorTruth& t = truth_;
  // Tension loops: first order towards the setpoint, rate limited.
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * dynamics_.tension_bandwidth_hz * duration_s);
  const double max_change = dynamics_.tension_rate_limit_N_per_s * duration_s;
  for (int i = 0; i < 3; ++i) {
    const double target = tension_gain_ * 1e-3 * setpoint_.tension_mN[i];
    t.tension_N[i] += std::clamp(alpha * (target - t.tension_N[i]), -max_change, max_change);
  }
  // Stage: the motor follows the commanded speed within its limit; the stage follows the motor through the
  // lead screw's backlash.
  const double setpoint_speed = 1e-3 * setpoint_.insertion_speed_um_per_s;
  const double speed = motor_stalled_ ? 0.0
                                      : std::clamp(setpoint_speed, -dynamics_.max_speed_mm_per_s,
                                                   dynamics_.max_speed_mm_per_s);
  t.motor_position_mm += speed * duration_s;
  const double half_gap = 0.5 * dynamics_.backlash_mm;
  t.stage_position_mm =
      std::clamp(t.stage_position_mm, t.motor_position_mm - half_gap, t.motor_position_mm + half_gap);
  stalled_for_s_ = (std::abs(setpoint_speed) > 1e-6 && speed == 0.0) ? stalled_for_s_ + duration_s : 0.0;
}

Command EmulatedActuators::beginStep(double dt_s) {
  ActuatorTruth& t = truth_;
  // Each setpoint from when the firmware applied it, within the step (a step of the state period would
  // otherwise move a command's effect by up to a period: 0.1 mm of insertion at 20 mm/s).
  const double end_s = t.time_s + dt_s, previous_stage = t.stage_position_mm;
  double at_s = t.time_s;
  // A setpoint stamped beyond the next step means the plant's clock has fallen behind the device's: now.
  while (!pending_.empty() && (pending_.front().from_s < end_s || pending_.front().from_s > end_s + dt_s)) {
    const double from_s = std::max(at_s, pending_.front().from_s);
    advanceActuators(from_s - at_s);
    setpoint_ = pending_.front().setpoint;
    pending_.pop_front();
    at_s = from_s;
  }
  advanceActuators(end_s - at_s);
  for (int i = 0; i < 3; ++i) t.setpoint_tension_N[i] = 1e-3 * setpoint_.tension_mN[i];
  t.setpoint_speed_mm_per_s = 1e-3 * setpoint_.insertion_speed_um_per_s;
  // The plant follows the stage's mean speed over the step: its travel is the stage's.
  const double stage_speed = dt_s > 0.0 ? (t.stage_position_mm - previous_stage) / dt_s : 0.0;
  stall_detected_ = stalled_for_s_ >= dynamics_.stall_detect_s;  // the firmware latches it

  Command command;
  command.sequence = ++plant_sequence_;
  command.valid_until_s = plant_time_s_ + 2.0 * dt_s + 1e-6;
  command.virtual_input(0) = stage_speed;
  for (int i = 0; i < 3; ++i) command.tendon_tensions_N(i) = std::max(0.0, t.tension_N[i]);
  t.time_s += dt_s;
  return command;
}

void EmulatedActuators::finishStep(const Measurement& plant_after) {
  ActuatorTruth& t = truth_;
  last_ = plant_after;
  plant_time_s_ = last_.time_s;
  for (int i = 0; i < 3; ++i) t.tip_mm[i] = last_.tip_position_mm(i);

  // The tracker: a frame every 1/rate, reported after the latency; while it has lost the tip, its frames
  // hold none (the schedule goes on, so a found tip comes at the rate again, not in a burst).
  const bool frame_due = dynamics_.tip_rate_hz > 0.0 && t.time_s + 1e-9 >= next_tip_s_;
  if (frame_due) next_tip_s_ += 1.0 / dynamics_.tip_rate_hz;
  if (frame_due && !tracker_lost_) {
    TipSample sample{};
    sample.acquired_s = t.time_s;
    sample.ready_s = t.time_s + dynamics_.tip_latency_s;
    Eigen::Vector3d direction = last_.tip_direction;
    for (int i = 0; i < 3; ++i) {
      sample.tip_um[i] = static_cast<std::int32_t>(
          std::lround(1e3 * (last_.tip_position_mm(i) + dynamics_.tip_noise_mm * unit_normal_(random_))));
      direction(i) += dynamics_.tip_direction_noise_rad * unit_normal_(random_);
    }
    direction.normalize();
    for (int i = 0; i < 3; ++i)
      sample.direction_ppm[i] = static_cast<std::int32_t>(std::lround(1e6 * direction(i)));
    tips_in_flight_.push_back(sample);
  }
  while (!tips_in_flight_.empty() && tips_in_flight_.front().ready_s <= t.time_s + 1e-9) {
    tip_ = tips_in_flight_.front();
    has_tip_ = true;
    tips_in_flight_.pop_front();
  }
}

ActuatorReadings EmulatedActuators::read() {
  ActuatorReadings r;
  r.stage_position_um = quantised(truth_.motor_position_mm, dynamics_.encoder_resolution_mm);
  r.stage_speed_um_per_s = static_cast<std::int32_t>(std::lround(
      1e3 * (motor_stalled_ ? 0.0
                            : std::clamp(truth_.setpoint_speed_mm_per_s, -dynamics_.max_speed_mm_per_s,
                                         dynamics_.max_speed_mm_per_s))));
  for (int i = 0; i < 3; ++i) {
    const double reading = truth_.tension_N[i] + dynamics_.load_cell_noise_N * unit_normal_(random_);
    r.tension_mN[i] = stuck_[i] ? stuck_reading_mN_[i] : quantised(reading, dynamics_.load_cell_resolution_N);
  }
  if (has_tip_) {
    r.measured |= SBP_MEASURED_TIP | SBP_MEASURED_TIP_AGE;
    r.tip_acquired_us = static_cast<std::uint64_t>(std::llround(1e6 * std::max(0.0, tip_.acquired_s)));
    for (int i = 0; i < 3; ++i) {
      r.tip_um[i] = tip_.tip_um[i];
      r.tip_direction_ppm[i] = tip_.direction_ppm[i];
    }
  }
  if (last_.has_insertion_force) {
    r.measured |= SBP_MEASURED_FORCE;
    r.insertion_force_mN = static_cast<std::int32_t>(std::lround(1e3 * last_.insertion_force_N));
  }
  if (stall_detected_) r.faults |= SBP_FAULT_MOTOR_STALL;
  return r;
}

}  // namespace stylet
