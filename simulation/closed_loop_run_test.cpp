#include "simulation/closed_loop_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "realtime/monotonic_clock.hpp"

namespace stylet {
namespace {

// A plant on a device's clock (it starts at 0.12 s) whose reading at one step comes a 5 ms slot late, as a
// bench's STATE does when the host woke after the next one had arrived; its tip may be as old as a tracker's.
class LateSlotPlant final : public PlantDriver {
 public:
  void reset() override {}
  Measurement readMeasurement() override {
    Measurement m;
    m.time_s = clock_s_ + (reads_++ == late_step ? 0.005 : 0.0);
    m.tip_position_mm = {0.0, 0.0, 20.0 * std::max(0.0, m.time_s - 0.12 - tip_age_s)};
    m.tip_age_s = tip_age_s;
    m.tip_direction = Eigen::Vector3d::UnitZ();
    return m;
  }
  void writeCommand(const Command&) override {}
  void advance(double duration_s) override { clock_s_ += duration_s; }
  void release() override {}
  int late_step = 3;
  double tip_age_s = 0.0;  ///< the tip as a tracker saw it this long before

 private:
  double clock_s_ = 0.12;
  int reads_ = 0;
};

// Hardware that paces the loop with its clock (advance waits for it, 20 ms a period) and whose first read
// waits 40 ms for its next state, as the bench driver's does.
class DevicePacedPlant final : public PlantDriver {
 public:
  PlantCapabilities capabilities() const override { return {false, true, false, false}; }
  void reset() override {}
  Measurement readMeasurement() override {
    if (!start_s_) {
      sleepUntilSeconds(monotonicSeconds() + 0.04);
      start_s_ = monotonicSeconds();
    }
    Measurement m;
    m.time_s = clock_s_;
    m.tip_position_mm = {0.0, 0.0, 20.0 * clock_s_};
    m.tip_direction = Eigen::Vector3d::UnitZ();
    return m;
  }
  void writeCommand(const Command&) override {}
  void advance(double duration_s) override {
    clock_s_ += duration_s;
    sleepUntilSeconds(*start_s_ + clock_s_);
  }
  void release() override {}

 private:
  std::optional<double> start_s_;
  double clock_s_ = 0.0;
};

class PreviewRecordingController final : public TipController {
 public:
  ControllerTiming timing() const override { return {2, 0.0}; }
  void reset() override {}
  Command update(const Measurement&, const Eigen::Matrix3Xd& preview, ControllerReport&) override {
    first_preview_z_mm.push_back(preview(2, 0));
    Command c;
    c.virtual_input << 20.0, 0.0, 0.0;
    return c;
  }
  std::vector<double> first_preview_z_mm;
};

class AsMeasured final : public TipSensor {
 public:
  SensorReading observe(const Measurement& truth, const PlantShape&, double) override {
    SensorReading reading;
    reading.measurement = truth;
    return reading;
  }
};

class ReferenceRecorder final : public StepObserver {
 public:
  void onStep(const StepRecord& record) override {
    reference_z_mm.push_back(record.reference_mm.z());
    loop_jitter_s.push_back(record.loop_jitter_s);
    error_mm.push_back(record.error_mm);
  }
  std::vector<double> reference_z_mm, loop_jitter_s, error_mm;
};

// A run of `steps` periods after a line along z at 20 mm/s, each reading given to the controller as it is.
struct RunAlongZ {
  RunAlongZ(PlantDriver& plant, double sample_time_s, int steps) {
    AsMeasured sensor;
    ReferenceSpec line;
    line.type = ReferenceType::line;  // its default velocity: 20 mm/s along z
    outcome = runClosedLoop(plant, controller, ReferenceTrajectory(line), sensor,
                            SafetyLimiter(SafetyLimits{}), loopSettings(sample_time_s, steps), recorder);
  }
  PreviewRecordingController controller;
  ReferenceRecorder recorder;
  ClosedLoopOutcome outcome;
};

// The moving target is sampled at the reading's time on the run's clock: at the late step 5 ms further on
// (the tip is there too), at the others on the grid k Ts; the controller's preview starts at the same point.
TEST(ClosedLoopRun, TheReferenceIsSampledAtTheReadingsTimeOnTheRunsClock) {
  LateSlotPlant plant;
  const RunAlongZ run(plant, 0.05, 6);
  ASSERT_FALSE(run.outcome.stopped_early) << run.outcome.stop_reason;
  ASSERT_EQ(run.recorder.reference_z_mm.size(), 7u);
  for (int k = 0; k <= 6; ++k) {
    const double run_time_s = k * 0.05 + (k == plant.late_step ? 0.005 : 0.0);
    EXPECT_DOUBLE_EQ(run.recorder.reference_z_mm[static_cast<std::size_t>(k)], 20.0 * run_time_s) << k;
    if (k < 6) {
      EXPECT_DOUBLE_EQ(run.controller.first_preview_z_mm[static_cast<std::size_t>(k)], 20.0 * run_time_s)
          << k;
    }
  }
}

// A tracker's tip is 50 ms old: it is compared with the moving target of when it was acquired (where it is
// exactly), not with the target of now, 1 mm further on at 20 mm/s.
TEST(ClosedLoopRun, AnAgedTipIsComparedWithTheTargetOfWhenItWasAcquired) {
  LateSlotPlant plant;
  plant.late_step = -1;
  plant.tip_age_s = 0.05;
  const RunAlongZ run(plant, 0.05, 6);
  ASSERT_FALSE(run.outcome.stopped_early) << run.outcome.stop_reason;
  ASSERT_EQ(run.recorder.error_mm.size(), 7u);
  for (std::size_t k = 0; k < run.recorder.error_mm.size(); ++k) {
    EXPECT_NEAR(run.recorder.error_mm[k], 0.0, 1e-9) << k;
    EXPECT_NEAR(run.recorder.reference_z_mm[k], 20.0 * 0.05 * double(k), 1e-9) << k;  // the target of now
  }
}

// A device-paced step begins when its reading is in: the first read's 40 ms wait for the device is not jitter
// of every step after it (counted from before that read, each would show some 40 ms). The median step is
// compared, so that a stall of this shared machine does not decide it.
TEST(ClosedLoopRun, TheFirstReadsWaitForTheDeviceIsNotCountedAsJitter) {
  DevicePacedPlant plant;
  const RunAlongZ run(plant, 0.02, 8);
  ASSERT_FALSE(run.outcome.stopped_early) << run.outcome.stop_reason;
  std::vector<double> jitter(run.recorder.loop_jitter_s.begin() + 1, run.recorder.loop_jitter_s.end());
  ASSERT_EQ(jitter.size(), 8u);
  std::nth_element(jitter.begin(), jitter.begin() + 4, jitter.end());
  EXPECT_LT(jitter[4], 0.02);
}

}  // namespace
}  // namespace stylet
