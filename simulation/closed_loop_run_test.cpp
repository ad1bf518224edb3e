#include "simulation/closed_loop_run.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stylet {
namespace {

// A plant on a device's clock (it starts at 0.12 s) whose reading at one step comes a 5 ms slot late, as a
// bench's STATE does when the host woke after the next one had arrived.
class LateSlotPlant final : public PlantDriver {
 public:
  void reset() override {}
  Measurement readMeasurement() override {
    Measurement m;
    m.time_s = clock_s_ + (reads_++ == late_step ? 0.005 : 0.0);
    m.tip_position_mm = {0.0, 0.0, 20.0 * (m.time_s - 0.12)};
    m.tip_direction = Eigen::Vector3d::UnitZ();
    return m;
  }
  void writeCommand(const Command&) override {}
  void advance(double duration_s) override { clock_s_ += duration_s; }
  void release() override {}
  int late_step = 3;

 private:
  double clock_s_ = 0.12;
  int reads_ = 0;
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
  void onStep(const StepRecord& record) override { reference_z_mm.push_back(record.reference_mm.z()); }
  std::vector<double> reference_z_mm;
};

// The moving target is sampled at the reading's time on the run's clock: at the late step 5 ms further on
// (the tip is there too), at the others on the grid k Ts; the controller's preview starts at the same point.
TEST(ClosedLoopRun, TheReferenceIsSampledAtTheReadingsTimeOnTheRunsClock) {
  LateSlotPlant plant;
  PreviewRecordingController controller;
  AsMeasured sensor;
  ReferenceRecorder recorder;
  ReferenceSpec line;
  line.type = ReferenceType::line;
  line.velocity_mm_per_s = {0.0, 0.0, 20.0};
  SafetyLimits limits;
  limits.max_insertion_speed_mm_per_s = 25.0;
  const ClosedLoopOutcome outcome = runClosedLoop(plant, controller, ReferenceTrajectory(line), sensor,
                                                  SafetyLimiter(limits), loopSettings(0.05, 6), recorder);
  ASSERT_FALSE(outcome.stopped_early) << outcome.stop_reason;
  ASSERT_EQ(recorder.reference_z_mm.size(), 7u);
  for (int k = 0; k <= 6; ++k) {
    const double run_time_s = k * 0.05 + (k == plant.late_step ? 0.005 : 0.0);
    EXPECT_DOUBLE_EQ(recorder.reference_z_mm[static_cast<std::size_t>(k)], 20.0 * run_time_s) << k;
    if (k < 6) {
      EXPECT_DOUBLE_EQ(controller.first_preview_z_mm[static_cast<std::size_t>(k)], 20.0 * run_time_s) << k;
    }
  }
}

}  // namespace
}  // namespace stylet
