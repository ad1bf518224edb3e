#include "hardware/emulated_actuators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stylet_bench_protocol.h"

namespace stylet {
namespace {

// A plant whose tip is the stage position along z; it records what it was commanded.
class StagePlant final : public PlantDriver {
 public:
  void reset() override {}
  Measurement readMeasurement() override {
    Measurement m;
    m.time_s = time_s;
    m.stage_position_mm = stage_mm;
    m.tip_position_mm = {0.0, 0.0, stage_mm};
    return m;
  }
  void writeCommand(const Command& c) override { last = c; }
  void advance(double dt) override {
    stage_mm += last.virtual_input(0) * dt;
    time_s += dt;
  }
  void release() override {}
  Command last;
  double time_s = 0.0, stage_mm = 0.0;
};

ActuatorDynamics quiet() {
  ActuatorDynamics d;
  d.load_cell_noise_N = 0.0;
  d.tip_noise_mm = 0.0;
  d.tip_direction_noise_rad = 0.0;
  d.backlash_mm = 0.0;
  return d;
}

// The actuators' clock now, as the firmware stamps what it applies.
std::uint64_t nowUs(const EmulatedActuators& a) {
  return static_cast<std::uint64_t>(std::llround(1e6 * a.truth().time_s));
}

ActuatorSetpoint tensions(std::int32_t mN, std::int32_t speed_um_per_s = 0) {
  ActuatorSetpoint s;
  s.insertion_speed_um_per_s = speed_um_per_s;
  for (auto& t : s.tension_mN) t = mN;
  return s;
}

TEST(EmulatedActuators, TheTensionLoopIsFirstOrderAtItsBandwidth) {
  StagePlant plant;
  ActuatorDynamics d = quiet();
  d.tension_rate_limit_N_per_s = 1e6;
  EmulatedActuators a(plant, d);
  a.apply(tensions(2000), nowUs(a));
  const double tau = 1.0 / (2.0 * M_PI * d.tension_bandwidth_hz);
  const double dt = 1e-4;
  for (int i = 0; i < static_cast<int>(std::round(tau / dt)); ++i) a.step(dt);
  EXPECT_NEAR(a.truth().tension_N[0], 2.0 * (1.0 - std::exp(-1.0)), 0.01);
  EXPECT_NEAR(plant.last.tendon_tensions_N(0), a.truth().tension_N[0], 1e-3);
}

TEST(EmulatedActuators, TheTensionRateIsLimited) {
  StagePlant plant;
  ActuatorDynamics d = quiet();
  d.tension_rate_limit_N_per_s = 10.0;
  EmulatedActuators a(plant, d);
  a.apply(tensions(5000), nowUs(a));
  for (int i = 0; i < 100; ++i) a.step(1e-3);  // 0.1 s at 10 N/s: 1 N at most
  EXPECT_NEAR(a.truth().tension_N[1], 1.0, 1e-9);
  a.safeStop(nowUs(a));
  for (int i = 0; i < 50; ++i) a.step(1e-3);
  EXPECT_NEAR(a.truth().tension_N[1], 0.5, 1e-9);  // released at the same rate
}

TEST(EmulatedActuators, LoadCellsAreQuantisedAndCanStickOrTheLoopOvershoot) {
  StagePlant plant;
  ActuatorDynamics d = quiet();
  d.load_cell_resolution_N = 0.05;
  EmulatedActuators a(plant, d);
  a.apply(tensions(1234), nowUs(a));
  for (int i = 0; i < 2000; ++i) a.step(1e-3);
  ActuatorReadings r = a.read();
  EXPECT_EQ(r.tension_mN[0] % 50, 0);
  EXPECT_EQ(r.tension_mN[0], 1250);
  a.stickLoadCell(0, true);
  a.apply(tensions(3000), nowUs(a));
  for (int i = 0; i < 2000; ++i) a.step(1e-3);
  r = a.read();
  EXPECT_EQ(r.tension_mN[0], 1250);  // stuck
  EXPECT_EQ(r.tension_mN[1], 3000);
  a.setTensionGain(1.5);
  for (int i = 0; i < 2000; ++i) a.step(1e-3);
  EXPECT_NEAR(a.truth().tension_N[1], 4.5, 1e-3);
}

TEST(EmulatedActuators, TheMotorHasASpeedLimitAndTheLeadScrewBacklash) {
  StagePlant plant;
  ActuatorDynamics d = quiet();
  d.max_speed_mm_per_s = 5.0;
  d.backlash_mm = 0.2;
  d.encoder_resolution_mm = 0.001;
  EmulatedActuators a(plant, d);
  a.apply(tensions(0, 50000), nowUs(a));  // 50 mm/s asked
  for (int i = 0; i < 100; ++i) a.step(1e-3);
  EXPECT_NEAR(a.truth().motor_position_mm, 0.5, 1e-9);
  EXPECT_NEAR(a.truth().stage_position_mm, 0.4, 1e-9);  // lags by half the gap
  EXPECT_EQ(a.read().stage_position_um, 500);           // the encoder is on the motor
  EXPECT_NEAR(plant.stage_mm, 0.4, 1e-9);
  a.apply(tensions(0, -1000), nowUs(a));  // reverse at 1 mm/s: the stage waits for the gap to close
  for (int i = 0; i < 150; ++i) a.step(1e-3);
  EXPECT_NEAR(a.truth().stage_position_mm, 0.4, 1e-9);
  for (int i = 0; i < 100; ++i) a.step(1e-3);
  EXPECT_NEAR(a.truth().stage_position_mm, 0.35, 1e-6);
}

TEST(EmulatedActuators, AStalledMotorIsDetected) {
  StagePlant plant;
  ActuatorDynamics d = quiet();
  EmulatedActuators a(plant, d);
  a.apply(tensions(0, 1000), nowUs(a));
  a.stallMotor(true);
  for (int i = 0; i < 40; ++i) a.step(1e-3);
  EXPECT_EQ(a.read().faults, 0u);
  for (int i = 0; i < 20; ++i) a.step(1e-3);
  EXPECT_EQ(a.read().faults, SBP_FAULT_MOTOR_STALL);
  EXPECT_NEAR(a.truth().motor_position_mm, 0.0, 1e-12);
}

// The plant steps every state period (5 ms); a command the firmware applies within a step moves the stage
// from then on, and one stamped after the step waits for the next.
TEST(EmulatedActuators, ASetpointTakesEffectWhenTheFirmwareAppliedIt) {
  StagePlant plant;
  ActuatorDynamics d = quiet();
  d.backlash_mm = 0.0;
  EmulatedActuators a(plant, d);
  a.apply(tensions(0, 10000), 2000);  // 10 mm/s from 2 ms
  a.apply(tensions(0, 0), 7000);      // stopped at 7 ms, in the next step
  a.step(0.005);
  EXPECT_NEAR(a.truth().stage_position_mm, 0.03, 1e-12);  // 3 ms at 10 mm/s
  EXPECT_NEAR(plant.last.virtual_input(0), 6.0, 1e-9);    // the plant follows the step's mean speed
  EXPECT_NEAR(a.truth().setpoint_speed_mm_per_s, 10.0, 1e-12);
  a.step(0.005);
  EXPECT_NEAR(a.truth().stage_position_mm, 0.05, 1e-12);  // 2 more ms, then stopped
  EXPECT_NEAR(a.truth().setpoint_speed_mm_per_s, 0.0, 1e-12);
}

// A tracker of 20 frames/s and 30 ms of latency.
ActuatorDynamics slowTracker() {
  ActuatorDynamics d = quiet();
  d.tip_rate_hz = 20.0;
  d.tip_latency_s = 0.03;
  return d;
}

TEST(EmulatedActuators, TheTipIsReportedAtTheTrackersRateAfterItsLatency) {
  StagePlant plant;
  EmulatedActuators a(plant, slowTracker());
  a.apply(tensions(0, 10000), nowUs(a));  // 10 mm/s
  for (int i = 0; i < 30; ++i) a.step(1e-3);
  EXPECT_EQ(a.read().measured & SBP_MEASURED_TIP, 0);
  a.step(1e-3);  // 31 ms: the frame taken at 1 ms arrives
  ActuatorReadings r = a.read();
  ASSERT_NE(r.measured & SBP_MEASURED_TIP, 0);
  EXPECT_EQ(r.tip_um[2], 10);  // the tip at 1 ms, not now
  EXPECT_NE(r.measured & SBP_MEASURED_TIP_AGE, 0);
  EXPECT_EQ(r.tip_acquired_us, 1000u);        // and when it was taken
  for (int i = 0; i < 59; ++i) a.step(1e-3);  // 90 ms: the frame taken at 50 ms arrived at 80 ms
  r = a.read();
  EXPECT_EQ(r.tip_um[2], 500);
  EXPECT_EQ(r.tip_acquired_us, 50'000u);
  EXPECT_EQ(r.tip_direction_ppm[2], 1000000);
}

TEST(EmulatedActuators, ALostTrackerKeepsItsLastTipAndFindsTheTipAgainAtItsRate) {
  StagePlant plant;
  EmulatedActuators a(plant, slowTracker());
  a.apply(tensions(0, 10000), nowUs(a));
  for (int i = 0; i < 90; ++i) a.step(1e-3);  // 90 ms: the frame of 50 ms
  a.loseTracker(true);
  for (int i = 0; i < 300; ++i) a.step(1e-3);  // 390 ms: the frames of 100 to 350 ms never come
  ActuatorReadings r = a.read();
  EXPECT_EQ(r.tip_acquired_us, 50'000u);
  EXPECT_EQ(r.tip_um[2], 500);
  a.loseTracker(false);
  for (int i = 0; i < 60; ++i) a.step(1e-3);  // 450 ms: the frame of 400 ms arrived at 430 ms
  r = a.read();
  EXPECT_EQ(r.tip_acquired_us, 400'000u);
  EXPECT_EQ(r.tip_um[2], 4000);
}

}  // namespace
}  // namespace stylet
