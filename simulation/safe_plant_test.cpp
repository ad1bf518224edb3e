#include "simulation/safe_plant.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "simulation/geometric_plant.hpp"

namespace stylet {
namespace {

// A plant that records what the host asked of it, to see the lifecycle and the commands as sent.
class RecordingPlant final : public PlantDriver {
 public:
  PlantCapabilities capabilities() const override { return capabilities_; }
  void configure() override { calls.push_back("configure"); }
  void activate() override { calls.push_back("activate"); }
  void deactivate() override { calls.push_back("deactivate"); }
  void cleanup() override { calls.push_back("cleanup"); }
  void reset() override {
    calls.push_back("reset");
    time_s_ = 0.0;
  }
  Measurement readMeasurement() override {
    Measurement m;
    m.time_s = time_s_;
    m.tip_position_mm = {0.0, 0.0, 20.0 * time_s_};
    return m;
  }
  void writeCommand(const Command& command) override { written.push_back(command); }
  void advance(double duration_s) override { time_s_ += duration_s; }
  void release() override { calls.push_back("release"); }
  std::optional<DeviceLimits> deviceLimits() override { return device_limits; }

  PlantCapabilities capabilities_;
  std::optional<DeviceLimits> device_limits;
  std::vector<std::string> calls;
  std::vector<Command> written;

 private:
  double time_s_ = 0.0;
};

Command insertWithTensions(double speed_mm_per_s, double t1, double t2, double t3) {
  Command c;
  c.virtual_input << speed_mm_per_s, 0.0, 0.0;
  c.tendon_tensions_N << t1, t2, t3;
  return c;
}

TEST(SafePlant, StartsAndShutsDownThroughTheLifecycleAndNeverResetsHardware) {
  RecordingPlant plant;
  plant.capabilities_ = {false, true, false, true};  // hardware that a person homes
  {
    SafePlant safe(plant, SafetyLimits{});
    safe.start();
    EXPECT_EQ(plant.calls, (std::vector<std::string>{"configure", "activate"}));
    EXPECT_THROW(safe.reset(), PlantError);
  }  // the destructor shuts a started plant down
  EXPECT_EQ(plant.calls,
            (std::vector<std::string>{"configure", "activate", "release", "deactivate", "cleanup"}));
}

TEST(SafePlant, ClampsEveryCommandAndStampsItsSequenceAndLifetime) {
  RecordingPlant plant;
  SafetyLimits limits;
  limits.max_tension_N = 3.0;
  limits.max_insertion_speed_mm_per_s = 10.0;
  limits.command_lifetime_periods = 2.0;
  SafePlant safe(plant, limits);
  safe.start();
  for (int k = 0; k < 3; ++k) {
    const Measurement m = safe.readChecked();
    const LimitedCommand sent = safe.step(insertWithTensions(24.0, 7.0, 1.0, -2.0), m, 0.05);
    EXPECT_TRUE(sent.clamped);
  }
  ASSERT_EQ(plant.written.size(), 3u);
  for (std::size_t i = 0; i < plant.written.size(); ++i) {
    const Command& c = plant.written[i];
    EXPECT_EQ(c.sequence, i + 1);
    EXPECT_NEAR(c.valid_until_s, 0.05 * static_cast<double>(i) + 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(c.insertionSpeed(), 10.0);
    EXPECT_EQ(c.tendon_tensions_N, Eigen::Vector3d(3.0, 1.0, 0.0));
  }
}

TEST(SafePlant, RefusesANonFiniteCommandWithoutSendingIt) {
  RecordingPlant plant;
  SafePlant safe(plant, SafetyLimits{});
  safe.start();
  const Measurement m = safe.readChecked();
  EXPECT_THROW(safe.step(insertWithTensions(std::nan(""), 0, 0, 0), m, 0.05), SafetyStop);
  EXPECT_TRUE(plant.written.empty());
}

TEST(SafePlant, TheDevicesLimitsTightenTheHosts) {
  RecordingPlant plant;
  plant.device_limits = DeviceLimits{2.0, 30.0, -1.0, 100.0};
  SafePlant safe(plant, SafetyLimits{});
  safe.start();
  EXPECT_DOUBLE_EQ(safe.limits().max_tension_N, 2.0);
  EXPECT_DOUBLE_EQ(safe.limits().max_insertion_speed_mm_per_s, 25.0);  // the host's is lower
  EXPECT_DOUBLE_EQ(safe.limits().max_depth_mm, 100.0);
  safe.reset();  // a fresh history keeps the device's limits
  EXPECT_DOUBLE_EQ(safe.limits().max_tension_N, 2.0);
}

TEST(SafePlant, AResetRestartsTheHistorySoTheRestartedClockIsNotStale) {
  RecordingPlant plant;
  SafePlant safe(plant, SafetyLimits{});
  safe.start();
  const Measurement m = safe.readChecked();
  safe.step(insertWithTensions(20.0, 1, 0, 0), m, 0.5);
  EXPECT_NO_THROW(safe.readChecked());
  safe.reset();
  EXPECT_NO_THROW(safe.readChecked()) << "t = 0 s again after a reset is not a stale measurement";
  EXPECT_THROW(safe.readChecked(), SafetyStop) << "without an advance it is";
}

TEST(SafePlant, AnOpenLoopProfileThatLeavesTheWorkspaceIsStopped) {
  GeometricPlantSettings settings;
  settings.input = PlantInput::virtual_rates;
  GeometricPlant plant(settings);
  SafetyLimits limits;
  limits.workspace_max_mm = {150.0, 150.0, 30.0};
  SafePlant safe(plant, limits);
  safe.start();
  const Command straight_in = insertWithTensions(20.0, 0, 0, 0);
  int steps = 0;
  try {
    for (; steps < 100; ++steps) safe.step(straight_in, safe.readChecked(), 0.1);
    FAIL() << "the tip went beyond z = 30 mm unchecked";
  } catch (const SafetyStop& stop) {
    EXPECT_NE(std::string(stop.what()).find("left the workspace"), std::string::npos) << stop.what();
  }
  EXPECT_EQ(steps, 16);  // 2 mm a step: z = 32 mm after the 16th
  EXPECT_EQ(safe.shutDown(), "");
}

}  // namespace
}  // namespace stylet
