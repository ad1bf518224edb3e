#include "apps/run/scenario_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/io/run_folder.hpp"
#include "apps/scenario/scenario.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("stylet_runner_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json readSummary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

// A camera run whose camera file is gone by the time the run sets its sensor up (it was there when the
// scenario was loaded, as in a batch of runs): the run fails before its first step and says so.
TEST(ScenarioRunner, ARunThatFailsAtSetUpEndsWithAFailedSummaryAndTheReason) {
  const fs::path dir = freshFolder("set_up_fails");
  const fs::path cameras = dir / "cameras.yaml";
  fs::copy_file("tests/broken_scenarios/camera_files/one_camera.yaml", cameras);
  const fs::path scenario_file = dir / "camera.yaml";
  std::ofstream(scenario_file) << "reference: {type: fixed, target_mm: [0, 0, 10]}\n"
                                  "duration_s: 0.5\n"
                                  "outputs: {plots: false}\n"
                                  "sensor: {type: camera, views: 1, camera_file: cameras.yaml}\n";
  const Scenario scenario = loadScenario(scenario_file.string());
  LoadedPlugins plugins = loadScenarioPlugins(scenario);
  fs::remove(cameras);
  const RunFolder folder(dir / "run");
  const RunReport report = runScenario(scenario, plugins, folder, false);
  EXPECT_EQ(report.state, "failed");
  EXPECT_NE(report.reason.find("cameras.yaml"), std::string::npos) << report.reason;
  const nlohmann::json summary = readSummary(folder.path());
  EXPECT_EQ(summary["state"], "failed");
  EXPECT_EQ(summary["stop_reason"], report.reason);
  EXPECT_EQ(summary["steps"], 0);
}

TEST(ScenarioRunner, ARunWhosePluginsDidNotLoadHasAFailedSummary) {
  const fs::path dir = freshFolder("plugins_fail");
  const Scenario scenario = loadScenario("scenarios/paper/fixed_target_1.yaml");
  const RunFolder folder(dir / "run");
  const RunReport report = failedRunReport(scenario, folder, "the driver plugin vanished");
  EXPECT_EQ(report.state, "failed");
  const nlohmann::json summary = readSummary(folder.path());
  EXPECT_EQ(summary["state"], "failed");
  EXPECT_EQ(summary["stop_reason"], "the driver plugin vanished");
  EXPECT_EQ(summary["scenario"], scenario.name);
}

}  // namespace
}  // namespace stylet
