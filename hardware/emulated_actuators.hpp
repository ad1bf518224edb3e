#pragma once
/// @file
/// The bench's actuators and sensors in front of a simulated plant, for the emulator: a tension loop of
/// limited bandwidth and rate, load cells with noise and quantisation, a stage motor with a speed limit, an
/// encoder on the motor shaft and backlash in the lead screw between motor and stage, stall detection, and a
/// tip tracker reporting at a camera's rate with latency and noise. Fault hooks make a load cell stick, the
/// tension loop overshoot and the motor stall.

#include <cstdint>
#include <deque>
#include <random>

#include "hardware/bench_actuators.hpp"
#include "simulation/plant_driver.hpp"

namespace stylet {

struct ActuatorDynamics {
  double tension_bandwidth_hz = 20.0;         ///< first-order closed tension loop
  double tension_rate_limit_N_per_s = 200.0;  ///< fastest change of a tendon's tension
  double load_cell_noise_N = 0.005;           ///< standard deviation
  double load_cell_resolution_N = 0.001;      ///< one count
  double max_speed_mm_per_s = 25.0;           ///< motor speed limit
  double encoder_resolution_mm = 0.0005;      ///< one count, on the motor side of the lead screw
  double backlash_mm = 0.01;                  ///< lead-screw dead band between motor and stage
  double stall_detect_s = 0.05;               ///< commanded to move but the motor did not, this long
  double tip_rate_hz = 30.0;                  ///< the bench tracker's frame rate; 0: no tip reported
  double tip_latency_s = 0.033;               ///< from acquisition to report
  double tip_noise_mm = 0.02;                 ///< standard deviation per axis
  double tip_direction_noise_rad = 0.002;     ///< standard deviation per axis
  std::uint64_t seed = 1;
};

/// What the emulator logs each physics step: the truth behind the readings.
struct ActuatorTruth {
  double time_s = 0.0;
  double setpoint_speed_mm_per_s = 0.0, motor_position_mm = 0.0, stage_position_mm = 0.0;
  double setpoint_tension_N[3] = {0, 0, 0}, tension_N[3] = {0, 0, 0};
  double tip_mm[3] = {0, 0, 0};
};

class EmulatedActuators final : public BenchActuators {
 public:
  /// plant: started (configured, reset, active), borrowed for the emulator's life.
  EmulatedActuators(PlantDriver& plant, const ActuatorDynamics& dynamics);

  /// A setpoint takes effect at now_us on the actuators' clock, the device's (within the step that covers
  /// it).
  void apply(const ActuatorSetpoint& setpoint, std::uint64_t now_us) override;
  void safeStop(std::uint64_t now_us) override;
  ActuatorReadings read() override;

  /// Advances the actuators and the plant by dt_s. Throws PlantError when the plant fails.
  void step(double dt_s);
  /// step() in two halves, so that the plant can be advanced outside a lock: beginStep advances the actuators
  /// by dt_s and returns what the plant is to follow; finishStep takes the plant's state after it.
  Command beginStep(double dt_s);
  void finishStep(const Measurement& plant_after);
  const ActuatorTruth& truth() const { return truth_; }

  // Fault injection.
  void stickLoadCell(int tendon, bool stuck);  ///< the reading holds while the tension changes
  void setTensionGain(double gain);  ///< the tension loop settles at gain x setpoint (overshoot > 1)
  void stallMotor(bool stalled);
  void loseTracker(bool lost);  ///< no new frames: the last tip stays, growing older

 private:
  PlantDriver& plant_;
  ActuatorDynamics dynamics_;
  std::mt19937_64 random_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  /// The tension loops and the stage over duration_s under setpoint_.
  void advanceActuators(double duration_s);

  ActuatorSetpoint setpoint_;
  struct TimedSetpoint {
    double from_s;
    ActuatorSetpoint setpoint;
  };
  std::deque<TimedSetpoint>
      pending_;  ///< applied by the firmware, from a time the actuators have not reached
  ActuatorTruth truth_;
  double tension_gain_ = 1.0, stalled_for_s_ = 0.0, plant_time_s_ = 0.0;
  bool motor_stalled_ = false, stall_detected_ = false, tracker_lost_ = false;
  bool stuck_[3] = {false, false, false};
  std::int32_t stuck_reading_mN_[3] = {0, 0, 0};
  std::uint64_t plant_sequence_ = 0;
  double next_tip_s_ = 0.0;
  struct TipSample {
    double acquired_s, ready_s;
    std::int32_t tip_um[3], direction_ppm[3];
  };
  std::deque<TipSample> tips_in_flight_;
  bool has_tip_ = false;
  TipSample tip_{};
  Measurement last_;
};

}  // namespace stylet
