// The `stylet` command end to end, as a user runs it.

#include <gtest/gtest.h>
#include <stylet/plugin_api.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using ::stylet::test::freshDir;
using ::stylet::test::Result;
using ::stylet::test::runStylet;
using ::stylet::test::summary;

TEST(Cli, RunWritesTheRunFolder) {
  const fs::path out = freshDir("run");
  const Result r = runStylet("run scenarios/paper/fixed_target_1.yaml --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_NEAR(s["final_error_mm"].get<double>(), 0.144, 0.005);
  EXPECT_EQ(s["steps"], 210);
  EXPECT_EQ(s["reference_mode"], "preview");
  EXPECT_NE(s["controller_plugin"].get<std::string>().find("libstylet_controller_bilinear_mpc.so"),
            std::string::npos);
  for (const char* key : {"max_error_mm", "rms_error_mm", "max_tension_N", "solver_failures"})
    EXPECT_TRUE(s.contains(key));
  EXPECT_GT(s["solve_time_us"]["median"].get<double>(), 0.0);
  EXPECT_GE(s["solve_time_us"]["p99"].get<double>(), s["solve_time_us"]["median"].get<double>());
  EXPECT_TRUE(fs::exists(out / "scenario.resolved.yaml"));
  std::ifstream log(out / "log.csv");
  int lines = 0;
  for (std::string line; std::getline(log, line);) ++lines;
  EXPECT_EQ(lines, 1 + 211);  // header, steps 0..209, final state
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* png : {"path_3d.png", "error.png", "virtual_inputs.png", "tensions.png"}) {
      EXPECT_GT(fs::file_size(out / png), 1000u) << png;
    }
  }
}

TEST(Cli, SeveralScenariosGetATableAndAFolderEach) {
  const fs::path out = freshDir("several");
  const Result r =
      runStylet("run scenarios/paper/fixed_target_2.yaml scenarios/paper/tension_fixed_target_2.yaml --out " +
                out.string() + " --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fixed_target_2"), std::string::npos);
  EXPECT_NE(r.output.find("0.1370"), std::string::npos);  // the paper's figure beside ours
  const auto tension = summary(out / "tension_fixed_target_2");
  EXPECT_LT(tension["final_error_mm"].get<double>(), 0.1);
  EXPECT_LE(tension["max_tension_N"].get<double>(), 7.0);
}

TEST(Cli, BrokenScenarioFailsCleanlyWithoutResults) {
  const fs::path out = freshDir("broken");
  const Result r = runStylet("run tests/broken_scenarios/05_horizon_not_integer.yaml --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("05_horizon_not_integer.yaml:3:12: controller.horizon: expected an integer"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, EveryShippedScenarioValidates) {
  for (const auto& entry : fs::recursive_directory_iterator("scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    // Calibration and camera files (`stylet calibrate`, `stylet camera-calibrate`) live beside the scenarios.
    std::ifstream file(entry.path());
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (text.find("format: stylet-calibration/1") != std::string::npos) continue;
    if (text.find("format: stylet-camera/1") != std::string::npos) continue;
    // Study files (scenarios/studies/) are checked by their own command, scenarios and all.
    const bool study = text.find("format: stylet-study/1") != std::string::npos;
    const Result r = runStylet((study ? "study validate " : "validate ") + entry.path().string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
  }
}

TEST(Cli, PluginsListsWhatItFoundAndWhyItRefusedOthers) {
  const Result r = runStylet("plugins");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("controller  bilinear_mpc"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("driver  geometric"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("driver  multibody"), std::string::npos) << r.output;
  const Result refused = runStylet("plugins");  // the test plugins are on no default path
  EXPECT_EQ(refused.output.find("test_abi3"), std::string::npos);
  const std::string env = "STYLET_PLUGIN_PATH=" STYLET_TEST_PLUGIN_DIR " ";
  FILE* pipe = popen((env + STYLET_BINARY + " plugins 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  pclose(pipe);
  EXPECT_NE(output.find("ABI version 3, host speaks " + std::to_string(STYLET_PLUGIN_ABI_VERSION)),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("missing symbol stylet_controller_entry"), std::string::npos) << output;
}

TEST(Cli, VersionNamesTheCommitAndTheSummaryRecordsIt) {
  const Result v = runStylet("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("stylet " STYLET_PROJECT_VERSION " (commit "), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("plugin ABI 4"), std::string::npos) << v.output;
  const fs::path out = freshDir("version");
  ASSERT_EQ(
      runStylet("run scenarios/paper/fixed_target_1.yaml --set steps=3 --set outputs.plots=false --out " +
                out.string())
          .exit_code,
      0);
  const auto s = summary(out);
  EXPECT_EQ(s["stylet_version"], STYLET_PROJECT_VERSION);
  EXPECT_GE(s["stylet_git_commit"].get<std::string>().size(), 7u);
  EXPECT_DOUBLE_EQ(s["controller_prediction_step_s"].get<double>(), 0.05);
  const Result none = runStylet("");
  EXPECT_EQ(none.exit_code, 2) << "no subcommand is a usage error";
  EXPECT_EQ(runStylet("run").exit_code, 2) << "CLI misuse exits 2, not a CLI11 code";
  EXPECT_EQ(runStylet("frobnicate").exit_code, 2);
  EXPECT_EQ(runStylet("--help").exit_code, 0);
}

TEST(Cli, ControllerNanStopsTheRunSafely) {
  const fs::path out = freshDir("nan");
  // The test plugin declares no keys, so the scenario gives none of the MPC's.
  fs::create_directories(out);
  std::ofstream(out / "fixed_target_1.yaml")
      << "reference: {type: fixed, target_mm: [5, -15, 150]}\ncontroller: {plugin: " STYLET_TEST_PLUGIN_DIR
         "/libstylet_controller_test_nan_after_3.so}\n";
  const Result r = runStylet("run " + (out / "fixed_target_1.yaml").string() + " --out " + out.string() +
                             " --set outputs.plots=false");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("stopped safely: fixed_target_1: controller returned a non-finite command"),
            std::string::npos)
      << r.output;
  const auto s = summary(out);
  EXPECT_TRUE(s["stopped_early"].get<bool>());
  EXPECT_EQ(s["steps"], 3);
}

TEST(Cli, PreviewTracksTighterThanHeld) {
  const fs::path preview = freshDir("preview"), held = freshDir("held");
  ASSERT_EQ(
      runStylet("run scenarios/paper/tracking_helix.yaml --set outputs.plots=false --out " + preview.string())
          .exit_code,
      0);
  ASSERT_EQ(runStylet("run scenarios/paper/tracking_helix.yaml --set outputs.plots=false --set "
                      "controller.reference_mode=held --out " +
                      held.string())
                .exit_code,
            0);
  const double preview_max = summary(preview)["max_error_mm"], held_max = summary(held)["max_error_mm"];
  EXPECT_LT(preview_max, 0.5);
  EXPECT_GT(held_max, 3.0 * preview_max);
}

}  // namespace

TEST(Cli, CalibrateWritesAFileThePluginsLoad) {
  const fs::path out = freshDir("calibrate");
  const Result r = runStylet("calibrate scenarios/multibody/calibration.yaml --out " + out.string() +
                             " --set calibration.tendons=[1] --set calibration.tension_levels_N=[2,6]"
                             " --set calibration.insertion_mm=60");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "calibration.yaml"));
  EXPECT_TRUE(fs::exists(out / "curvature_fits.csv"));
  // Measured paths (here the ones just written) give the same fit without running the plant.
  const fs::path again = freshDir("calibrate_csv");
  const Result csv =
      runStylet("calibrate scenarios/multibody/calibration.yaml --trajectories " +
                (out / "paths.csv").string() + " --out " + again.string() + " --set calibration.tendons=[1]");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  const auto firstLine = [](const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
      if (line.find("curvature_per_tension_per_mm_N") != std::string::npos) return line;
    return std::string();
  };
  EXPECT_EQ(firstLine(again / "calibration.yaml"), firstLine(out / "calibration.yaml"));
  EXPECT_FALSE(firstLine(out / "calibration.yaml").empty());
  // A broken trajectories file names its line.
  std::ofstream(again / "broken.csv") << "tendon,tension_N,x_mm,y_mm,z_mm\n1,2,0,0\n";
  const Result broken = runStylet("calibrate scenarios/multibody/calibration.yaml --trajectories " +
                                  (again / "broken.csv").string() + " --out " + again.string());
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.output.find("broken.csv:2: expected 5 finite numbers"), std::string::npos)
      << broken.output;
  // The controller plugin loads what calibrate wrote.
  const Result v =
      runStylet("validate scenarios/paper/fixed_target_1.yaml --set controller.mapping.calibration_file=" +
                fs::absolute(out / "calibration.yaml").string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
}

TEST(Cli, CompareReportsTheErrorAgainstDepth) {
  const fs::path out = freshDir("compare");
  const Result r = runStylet("compare scenarios/multibody/open_loop_one_tendon.yaml --out " + out.string() +
                             " --set duration_s=2 --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("open_loop_one_tendon"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "compare.csv"));
  // Compare needs an open-loop scenario.
  EXPECT_EQ(runStylet("compare scenarios/paper/fixed_target_1.yaml --out " + out.string()).exit_code, 2);
}

TEST(Cli, SweepRunsEveryCombinationAndSummarizesEachValue) {
  const fs::path out = freshDir("sweep");
  const Result r =
      runStylet("sweep scenarios/paper/fixed_target_1.yaml --out " + out.string() +
                " --set outputs.plots=false --set steps=60"
                " --vary 'reference.target_mm=[[0, 5, 50], [0, -5, 50]]' --vary 'controller.horizon=[3, 5]'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* run : {"001", "002", "003", "004"})
    EXPECT_TRUE(fs::exists(out / "runs" / run / "summary.json"));
  // Run 003 is the second target with the first horizon (the last axis varies fastest), as its folder says.
  const auto third = summary(out / "runs" / "003");
  EXPECT_NEAR(third["final_position_mm"][1].get<double>(), -5.0, 0.5);
  std::ifstream resolved(out / "runs" / "003" / "scenario.resolved.yaml");
  const std::string text((std::istreambuf_iterator<char>(resolved)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("horizon: 3"), std::string::npos);
  // sweep.csv: a header and one row per run, with the run's own figures.
  std::ifstream csv(out / "sweep.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[3].rfind("003,ok,", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find("\"[0, -5, 50]\",3,"), std::string::npos) << lines[3];
  std::ifstream summary_csv(out / "sweep_summary.csv");
  std::vector<std::string> summary_lines;
  for (std::string line; std::getline(summary_csv, line);) summary_lines.push_back(line);
  ASSERT_EQ(summary_lines.size(), 1u + 1u + 2u + 2u);  // header, all, two targets, two horizons
  EXPECT_EQ(summary_lines[1].rfind("all,,4,0,", 0), 0u);
}

TEST(Cli, SweepRejectsABadValueBeforeRunning) {
  const fs::path out = freshDir("sweep_bad");
  const Result r = runStylet("sweep scenarios/paper/fixed_target_1.yaml --out " + out.string() +
                             " --vary 'controller.horizon=[5, five]'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("controller.horizon: expected an integer"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(runStylet("sweep scenarios/paper/fixed_target_1.yaml --out " + out.string() +
                      " --vary controller.horizon=5")
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(out));
}

// The shipped asymmetry pair (README "Directional asymmetry"; scenarios/studies/asymmetry.yaml has the
// 20-pair study): with one shared c the controller expects more curvature from the weak tendon 1 than it
// gives, so the +y run ends short of its target and farther off than its -y mirror; the per-tendon
// calibration takes that away.
TEST(Cli, SharedCalibrationUndershootsTowardTheWeakTendonAndPerTendonCalibrationDoesNot) {
  const fs::path out = freshDir("asymmetry");
  const Result r = runStylet("run scenarios/multibody/asymmetry/tracking_*.yaml --out " + out.string() +
                             " --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto final_error = [&](const std::string& name) {
    return summary(out / name)["final_error_mm"].get<double>();
  };
  const double shared_plus = final_error("tracking_plus_y_shared_c");
  const double shared_minus = final_error("tracking_minus_y_shared_c");
  const double per_tendon_plus = final_error("tracking_plus_y_per_tendon_c");
  EXPECT_LT(summary(out / "tracking_plus_y_shared_c")["final_position_mm"][1].get<double>(), 10.0 - 0.05);
  EXPECT_GT(shared_plus, 2.0 * shared_minus);
  EXPECT_LT(per_tendon_plus, 0.6 * shared_plus);
  for (const char* name : {"tracking_plus_y_shared_c", "tracking_minus_y_shared_c",
                           "tracking_plus_y_per_tendon_c", "tracking_minus_y_per_tendon_c"}) {
    EXPECT_LE(summary(out / name)["max_tension_N"].get<double>(), 7.0) << name;
    EXPECT_LT(final_error(name), 1.0) << name;
  }
}

TEST(Cli, MultibodyRunLogsTheInsertionForceAndStopsSafelyAtItsLimit) {
  const fs::path out = freshDir("insertion_force");
  Result r = runStylet("run scenarios/multibody/default_insertion.yaml --out " + out.string() +
                       " --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double max_force = summary(out)["max_insertion_force_N"].get<double>();
  EXPECT_GT(max_force, 1.0);  // 0.3 N cutting + 0.005 N/mm over ~245 mm inserted
  std::ifstream log(out / "log.csv");
  std::string header, row;
  std::getline(log, header);
  std::getline(log, row);
  const auto column = [](const std::string& line, int index) {
    std::stringstream cells(line);
    std::string cell;
    for (int i = 0; i <= index; ++i) std::getline(cells, cell, ',');
    return cell;
  };
  int force_column = -1;
  for (int i = 0; i < 64; ++i)
    if (column(header, i) == "insertion_force_N") force_column = i;
  ASSERT_GE(force_column, 0) << header;
  EXPECT_FALSE(column(row, force_column).empty()) << row;  // the column is filled

  r = runStylet("run scenarios/multibody/default_insertion.yaml --out " + out.string() +
                " --set outputs.plots=false --set safety.max_insertion_force_N=1.0");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto stopped = summary(out);
  EXPECT_NE(stopped["stop_reason"].get<std::string>().find("insertion force"), std::string::npos);
  EXPECT_LT(stopped["final_position_mm"][2].get<double>(), 150.0);  // stopped well before the 200 mm

  // The geometric plant measures no force: no column value, no summary entry, no stop.
  r = runStylet("run scenarios/paper/fixed_target_1.yaml --out " + out.string() +
                " --set outputs.plots=false --set safety.max_insertion_force_N=0.001");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(summary(out).contains("max_insertion_force_N"));
}

namespace {

TEST(Cli, SummarizeTabulatesFinishedRunsFromTheirSummaries) {
  const fs::path out = freshDir("summarize");
  const Result run = runStylet(
      "run scenarios/paper/fixed_target_1.yaml scenarios/multibody/default_insertion.yaml "
      "--set outputs.plots=false --out " +
      out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Result table = runStylet("summarize " + (out / "fixed_target_1").string() + " " +
                                 (out / "default_insertion").string() + " --title 'Two runs'");
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_EQ(table.output.rfind("Two runs\n\n| run | state | final error mm | paper |", 0), 0u)
      << table.output;
  const double final_error = summary(out / "fixed_target_1")["final_error_mm"].get<double>();
  char expected[64];
  std::snprintf(expected, sizeof(expected), "| fixed_target_1 | finished | %.4f | 0.144 |", final_error);
  EXPECT_NE(table.output.find(expected), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("| default_insertion | finished | - | - | - |"), std::string::npos)
      << table.output;
  const Result missing = runStylet("summarize " + out.string());  // the parent holds no summary.json
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("summary.json: no such file"), std::string::npos) << missing.output;
}

}  // namespace
