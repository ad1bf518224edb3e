// Loading plugins: every failure names the file and the reason; the host stops safely on a bad command.

#include "plugins/plugin_loader.hpp"

#include <gtest/gtest.h>

#include "apps/scenario/scenario.hpp"
#include <stylet/plugin_api.h>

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
  EXPECT_NE(loadError(file).find(file + ": API struct size 8, below the"), std::string::npos) << loadError(file);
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

class RecordingObserver final : public StepObserver {
 public:
  void onStep(const StepRecord& r) override { records.push_back(r); }
  std::vector<StepRecord> records;
};

TEST(HostSafety, NanCommandStopsSafelyAndClampsBeforeIt) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto controller = loadControllerPlugin(kDir + "/libstylet_controller_test_nan_after_3.so", yamlOnly("a: 1"));
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  IdealTipSensor sensor;
  RecordingObserver observer;
  const ClosedLoopOutcome outcome = runClosedLoop(*plant, *controller, ReferenceTrajectory(s.reference),
                                                  sensor, SafetyLimiter(s.safety), {0.05, 50}, observer);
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

TEST(HostSafety, MissedDeadlineStopsSafely) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto controller = loadControllerPlugin(s.controller_plugin, s.controller_config);
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  IdealTipSensor sensor;
  SafetyLimits limits = s.safety;
  limits.controller_deadline_s = 1e-9;  // no solve is that fast
  RecordingObserver observer;
  const ClosedLoopOutcome outcome = runClosedLoop(*plant, *controller, ReferenceTrajectory(s.reference),
                                                  sensor, SafetyLimiter(limits), {0.05, 10}, observer);
  EXPECT_TRUE(outcome.stopped_early);
  EXPECT_EQ(outcome.steps_completed, 0);
  EXPECT_NE(outcome.stop_reason.find("missed its deadline"), std::string::npos);
}

}  // namespace
}  // namespace stylet
