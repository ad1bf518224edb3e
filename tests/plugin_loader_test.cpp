// Loading plugins: every failure names the file and the reason; the host stops safely on a bad command.

#include "plugins/plugin_loader.hpp"

#include <gtest/gtest.h>
#include <stylet/plugin_api.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "apps/scenario/scenario.hpp"
#include "sensing/ideal_tip_sensor.hpp"
#include "simulation/closed_loop_run.hpp"

namespace stylet {
namespace {

const std::string kDir = STYLET_TEST_PLUGIN_DIR;

PluginConfiguration yamlOnly(const std::string& yaml) {
  PluginConfiguration c;
  c.yaml = yaml;
  c.loop_period_s = 0.05;
  return c;
}

std::string loadError(const std::string& file, const std::string& config = "a: 1") {
  try {
    loadControllerPlugin(file, yamlOnly(config));
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, MissingFile) {
  EXPECT_EQ(loadError(kDir + "/libstylet_controller_nothing.so"),
            kDir + "/libstylet_controller_nothing.so: no such file");
}

TEST(PluginLoader, UnknownNameListsTheSearchPath) {
  const std::string e = loadError("no_such_controller");
  EXPECT_NE(e.find("libstylet_controller_no_such_controller.so: not found in"), std::string::npos) << e;
}

TEST(PluginLoader, NotASharedLibrary) {
  const std::string e = loadError("scenarios/README.md.so");
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  const std::string readme = std::filesystem::absolute("scenarios/README.md").string();
  const std::string e2 = loadError(readme);
  EXPECT_NE(e2.find(readme + ": cannot load:"), std::string::npos) << e2;
}

TEST(PluginLoader, MissingEntrySymbol) {
  const std::string file = kDir + "/libstylet_controller_test_no_entry.so";
  EXPECT_EQ(loadError(file), file + ": missing symbol stylet_controller_entry");
}

TEST(PluginLoader, APluginOfTheOlderMajorVersionIsRefusedWithTheReason) {
  const std::string file = kDir + "/libstylet_controller_test_abi3.so";
  EXPECT_EQ(loadError(file), file + ": ABI version 3, host speaks 4 (rebuild the plugin against this SDK)");
}

TEST(PluginLoader, AnApiTableBelowTheMinimumSizeIsRefused) {
  const std::string file = kDir + "/libstylet_controller_test_bad_size.so";
  EXPECT_NE(loadError(file).find(file + ": API struct size 8, below the"), std::string::npos)
      << loadError(file);
}

TEST(PluginLoader, RejectedConfiguration) {
  const std::string file = kDir + "/libstylet_controller_test_valid.so";
  EXPECT_EQ(loadError(file, "x"), file + ": rejected its configuration: config starts with x");
  // The real MPC plugin names the key it misses (the host normally passes every declared key).
  const std::string mpc = loadError("bilinear_mpc", "horizon: 5\n");
  EXPECT_NE(mpc.find("rejected its configuration: horizon: missing"), std::string::npos) << mpc;
}

TEST(PluginLoader, FindsTheShippedPluginsByName) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  EXPECT_NO_THROW(loadControllerPlugin(s.controller_plugin, s.controller_config));
  EXPECT_NO_THROW(loadDriverPlugin(s.plant_driver, s.plant_config));
  bool listed = false;
  for (const auto& p : discoverPlugins()) {
    if (!p.usable || p.info.name != "bilinear_mpc") continue;
    listed = true;
    bool has_horizon = false;
    for (const auto& key : p.info.keys) has_horizon = has_horizon || key.path == "horizon";
    EXPECT_TRUE(has_horizon) << "the plugin declares its own keys";
  }
  EXPECT_TRUE(listed);
}

std::string plantError(const std::function<void()>& call) {
  try {
    call();
  } catch (const PlantError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLifecycle, CommandsNeedAnActiveDriverAFreshSequenceAndAnUnexpiredValidity) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  Command command;
  command.virtual_input << 10.0, 0.0, 0.0;
  command.sequence = 1;
  EXPECT_NE(plantError([&] { plant->writeCommand(command); }).find("not allowed while unconfigured"),
            std::string::npos);
  plant->configure();
  EXPECT_NE(plantError([&] { plant->writeCommand(command); }).find("not allowed while inactive"),
            std::string::npos);
  plant->activate();
  EXPECT_EQ(plantError([&] { plant->writeCommand(command); }), "");
  EXPECT_NE(plantError([&] { plant->writeCommand(command); }).find("sequence 1 is not after 1"),
            std::string::npos);
  command.sequence = 2;
  command.valid_until_s = 0.1;
  plant->writeCommand(command);
  // Holding it past its validity is refused, and the plant is released rather than left moving.
  EXPECT_NE(plantError([&] { plant->advance(0.5); }).find("past its expiry"), std::string::npos);
  const double depth = plant->readMeasurement().tip_position_mm.z();
  plant->advance(0.05);
  EXPECT_DOUBLE_EQ(plant->readMeasurement().tip_position_mm.z(), depth);
  command.sequence = 3;
  command.valid_until_s = -1.0;  // already expired at the plant's clock
  EXPECT_NE(plantError([&] { plant->writeCommand(command); }).find("expired"), std::string::npos);
}

TEST(PluginLifecycle, APlantFailureLatchesTheFaultUntilClearedByRequest) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  startPlant(*plant);
  Command command;
  command.sequence = 1;
  command.virtual_input << std::nan(""), 0.0, 0.0;
  EXPECT_NE(plantError([&] { plant->writeCommand(command); }).find("non-finite command"), std::string::npos);
  const std::string latched = plantError([&] { plant->readMeasurement(); });
  EXPECT_NE(latched.find("not allowed while fault (geometric plant: non-finite command)"), std::string::npos)
      << latched;
  EXPECT_EQ(plantError([&] { plant->release(); }), "") << "release is allowed in every state";
  plant->clearFault();  // a person's re-arm
  plant->activate();
  EXPECT_EQ(plantError([&] { plant->readMeasurement(); }), "");
}

TEST(PluginShape, AShapeOfMoreThan4096PointsReachesTheHostWhole) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  startPlant(*plant);
  Command command;
  command.virtual_input << 20.0, 0.01, 0.0;
  for (int k = 0; k < 5000; ++k) {
    plant->writeCommand(command);
    plant->advance(0.01);
  }
  PlantShape shape;
  ASSERT_TRUE(plant->readShape(shape));
  ASSERT_EQ(shape.centerline_mm.size(), 5001u);  // the start and one point per advance
  EXPECT_LT((shape.centerline_mm.back() - plant->readMeasurement().tip_position_mm).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(shape.centerline_radius_mm, 0.915);
}

TEST(PluginShape, TheMultibodyPlantsLinksDisksAndTendonsCrossTheAbi) {
  const Scenario s = loadScenario("scenarios/multibody/default_insertion.yaml");
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  startPlant(*plant);
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  command.tendon_tensions_N << 4.0, 0.0, 0.0;
  plant->writeCommand(command);
  plant->advance(1.0);
  PlantShape shape;
  ASSERT_TRUE(plant->readShape(shape));
  EXPECT_EQ(shape.centerline_mm.size(), 33u);
  EXPECT_EQ(shape.bodies.size(), 48u);  // 32 links and 16 routing disks
  ASSERT_EQ(shape.tendons_mm.size(), 3u);
  for (const auto& route : shape.tendons_mm) EXPECT_EQ(route.size(), 65u);
  EXPECT_LT((shape.centerline_mm.back() - plant->readMeasurement().tip_position_mm).norm(), 1e-9);
  EXPECT_EQ(plant->articulatedTwist().size(), 8u);
}

TEST(PluginAbi, DriversBuiltAgainstAnOlderAndANewerHeaderRunTheLoop) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml", {"steps=40"});
  for (const std::string age : {"older", "newer"}) {
    auto controller = loadControllerPlugin(s.controller_plugin, s.controller_config);
    auto plant = loadDriverPlugin(kDir + "/libstylet_driver_test_" + age + ".so", PluginConfiguration{});
    IdealTipSensor sensor;
    class Last final : public StepObserver {
     public:
      void onStep(const StepRecord& r) override { last = r; }
      StepRecord last;
    } observer;
    const ClosedLoopOutcome outcome =
        runClosedLoop(*plant, *controller, ReferenceTrajectory(s.reference), sensor, SafetyLimiter(s.safety),
                      loopSettings(0.05, 40), observer);
    EXPECT_FALSE(outcome.stopped_early) << age << ": " << outcome.stop_reason;
    EXPECT_GT(observer.last.truth.tip_position_mm.z(), 20.0) << age;  // it inserted
    EXPECT_EQ(observer.last.truth.applied_command_sequence, 40u)
        << age << ": every command applied once, in order";
    // The tip's age (4.6) crosses from the newer driver; the older one has no such member: age 0.
    EXPECT_EQ(observer.last.truth.tip_age_s, age == "newer" ? 0.025 : 0.0) << age;
    PlantShape shape;
    EXPECT_FALSE(plant->readShape(shape)) << age << ": neither has a shape function";
  }
}

TEST(HostSafety, AFailedReleaseIsReportedAndTheRunCountsAsStopped) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml", {"steps=10"});
  auto controller = loadControllerPlugin(s.controller_plugin, s.controller_config);
  auto plant = loadDriverPlugin(kDir + "/libstylet_driver_test_release_fails.so", PluginConfiguration{});
  IdealTipSensor sensor;
  class Null final : public StepObserver {
   public:
    void onStep(const StepRecord&) override {}
  } observer;
  const ClosedLoopOutcome outcome =
      runClosedLoop(*plant, *controller, ReferenceTrajectory(s.reference), sensor, SafetyLimiter(s.safety),
                    loopSettings(0.05, 10), observer);
  EXPECT_TRUE(outcome.stopped_early) << "the run reached its end, but the plant is not known to be safe";
  EXPECT_FALSE(outcome.safe_state_reached);
  EXPECT_NE(outcome.stop_reason.find(
                "release failed: libstylet_driver_test_release_fails.so release: tendon motor 2 "
                "does not respond"),
            std::string::npos)
      << outcome.stop_reason;
}

class RecordingObserver final : public StepObserver {
 public:
  void onStep(const StepRecord& r) override { records.push_back(r); }
  std::vector<StepRecord> records;
};

TEST(HostSafety, NanCommandStopsSafelyAndClampsBeforeIt) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto controller =
      loadControllerPlugin(kDir + "/libstylet_controller_test_nan_after_3.so", yamlOnly("a: 1"));
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  IdealTipSensor sensor;
  RecordingObserver observer;
  const ClosedLoopOutcome outcome =
      runClosedLoop(*plant, *controller, ReferenceTrajectory(s.reference), sensor, SafetyLimiter(s.safety),
                    loopSettings(0.05, 50), observer);
  EXPECT_TRUE(outcome.stopped_early);
  EXPECT_EQ(outcome.steps_completed, 3);
  EXPECT_EQ(outcome.stop_reason, "controller returned a non-finite command");
  ASSERT_GE(observer.records.size(), 3u);
  EXPECT_TRUE(observer.records[0].clamped);
  EXPECT_DOUBLE_EQ(observer.records[0].command.tendon_tensions_N(0), 7.0);
  // After the stop the plant holds still: nothing was commanded and release() zeroed the input. The run left
  // it unconfigured; bring it back without a reset.
  plant->configure();
  plant->activate();
  const Measurement before = plant->readMeasurement();
  plant->advance(1.0);
  EXPECT_LT((plant->readMeasurement().tip_position_mm - before.tip_position_mm).norm(), 1e-12);
}

// Paper target 1's loop with a controller deadline no solve meets, two overruns in a row allowed.
struct LoopPastItsDeadline {
  Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  std::unique_ptr<TipController> controller = loadControllerPlugin(s.controller_plugin, s.controller_config);
  std::unique_ptr<PlantDriver> plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  IdealTipSensor sensor;
  RecordingObserver observer;
  ClosedLoopOutcome run(const ClosedLoopSettings& settings) {
    SafetyLimits limits = s.safety;
    limits.controller_deadline_s = 1e-9;  // no solve is that fast
    limits.max_consecutive_overruns = 2;
    return runClosedLoop(*plant, *controller, ReferenceTrajectory(s.reference), sensor, SafetyLimiter(limits),
                         settings, observer);
  }
};

TEST(HostSafety, AnUnpacedSimulationIsNotHeldToTheWallClockDeadlineButCountsTheSlowSolves) {
  LoopPastItsDeadline loop;
  const ClosedLoopOutcome outcome = loop.run(loopSettings(0.05, 10));
  const RecordingObserver& observer = loop.observer;
  EXPECT_FALSE(outcome.stopped_early) << outcome.stop_reason;
  ASSERT_EQ(observer.records.size(), 11u);
  for (std::size_t k = 0; k + 1 < observer.records.size(); ++k) {
    EXPECT_FALSE(observer.records[k].overrun);  // every command is the controller's own
    EXPECT_TRUE(observer.records[k].slow_solve);
    EXPECT_GT(observer.records[k].command.insertionSpeed(), 0.0);
  }
}

TEST(HostSafety, MissedDeadlinesHoldThePreviousCommandThenStopSafely) {
  LoopPastItsDeadline loop;
  std::vector<std::string> events;
  ClosedLoopSettings settings = loopSettings(0.05, 10);
  settings.wall_clock_pacing = true;  // the deadline holds where time is real
  settings.event = [&](const std::string& e) { events.push_back(e); };
  const ClosedLoopOutcome outcome = loop.run(settings);
  const RecordingObserver& observer = loop.observer;
  EXPECT_TRUE(outcome.stopped_early);
  EXPECT_EQ(outcome.steps_completed, 2);  // two held periods, the third overrun stops
  EXPECT_NE(outcome.stop_reason.find("missed its deadline"), std::string::npos);
  EXPECT_NE(outcome.stop_reason.find("3 in a row"), std::string::npos) << outcome.stop_reason;
  ASSERT_EQ(observer.records.size(), 3u);
  for (const StepRecord& r : observer.records) EXPECT_TRUE(r.overrun);
  // Nothing was sent before the first overrun, so what is held is the stop command.
  EXPECT_EQ(observer.records[0].command.tendon_tensions_N, Eigen::Vector3d::Zero());
  EXPECT_EQ(observer.records[0].command.insertionSpeed(), 0.0);
  ASSERT_GE(events.size(), 4u);
  EXPECT_EQ(events[0], "configure: done");
  EXPECT_NE(std::find(events.begin(), events.end(), "release: done"), events.end());
  EXPECT_EQ(events.back(), "cleanup: done");
}

}  // namespace
}  // namespace stylet
