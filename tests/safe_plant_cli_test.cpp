// Every subcommand that sends commands goes through the host's safety layer (simulation/safe_plant.hpp):
// the limits of the scenario's safety section apply to open-loop comparison, calibration insertions and
// sweeps as they do to `stylet run`.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace stylet {
namespace {

using test::freshDir;
using test::Result;
using test::runStylet;
namespace fs = std::filesystem;

// The fields of a CSV file's last line.
std::vector<std::string> lastRow(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> fields;
  std::stringstream row(last);
  for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
  return fields;
}

// compare.csv column 3 is the plant's tip y [mm].
double finalPlantY(const fs::path& run) { return std::stod(lastRow(run / "compare.csv").at(3)); }

const std::string kOneTendon =
    "compare scenarios/multibody/open_loop_one_tendon.yaml --set duration_s=3 --set outputs.plots=false";

TEST(SafePlantCli, CompareClampsTheProfilesTensionsAtTheHostsLimit) {
  const fs::path free = freshDir("safe_compare_free"), limited = freshDir("safe_compare_limited");
  const Result a = runStylet(kOneTendon + " --out " + free.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(a.output.find("clamped"), std::string::npos) << a.output;
  const Result b = runStylet(kOneTendon + " --set safety.max_tension_N=1 --out " + limited.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("clamped 60 of 60 commands"), std::string::npos) << b.output;
  // 5 N against 1 N on one tendon: the deflection is about five times smaller (kappa = c tau).
  const double ratio = finalPlantY(limited) / finalPlantY(free);
  EXPECT_GT(ratio, 0.15);
  EXPECT_LT(ratio, 0.25);
}

TEST(SafePlantCli, CompareStopsAProfileThatLeavesTheWorkspace) {
  const fs::path out = freshDir("safe_compare_workspace");
  const Result r =
      runStylet(kOneTendon + " --set safety.workspace_max_mm=[150,150,30] --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("stopped safely: open_loop_one_tendon: tip at"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left the workspace box"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(tensions released, insertion stopped)"), std::string::npos) << r.output;
  EXPECT_LE(std::stod(lastRow(out / "compare.csv").at(4)), 31.0) << "the tip went on past z = 30 mm";
}

TEST(SafePlantCli, CompareStopsAtTheDepthLimit) {
  const fs::path out = freshDir("safe_compare_depth");
  const Result r = runStylet(kOneTendon + " --set safety.max_depth_mm=5 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("insertion depth limit"), std::string::npos) << r.output;
}

const std::string kCalibrate =
    "calibrate scenarios/multibody/calibration.yaml --set calibration.tension_levels_N=[5,7,10] "
    "--set calibration.tendons=[1] --set calibration.insertion_mm=60";

TEST(SafePlantCli, CalibrateRefusesALevelAboveTheTensionLimitBeforeAnythingMoves) {
  const fs::path out = freshDir("safe_calibrate_refused");
  const Result r = runStylet(kCalibrate + " --set safety.max_tension_N=7 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("calibration.tension_levels_N: 10 N is above safety.max_tension_N = 7 N"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "paths.csv"));
  const Result speed = runStylet(kCalibrate +
                                 " --set safety.max_tension_N=10 "
                                 "--set safety.max_insertion_speed_mm_per_s=10 --out " +
                                 out.string());
  EXPECT_EQ(speed.exit_code, 2) << speed.output;
  EXPECT_NE(speed.output.find("calibration.insertion_speed_mm_per_s: 20 mm/s is above"), std::string::npos)
      << speed.output;
}

TEST(SafePlantCli, CalibrateWithTheLimitRaisedReachesEveryLevel) {
  const fs::path out = freshDir("safe_calibrate_raised");
  const Result r = runStylet(kCalibrate + " --set safety.max_tension_N=10 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // curvature_fits.csv: tendon, tension_N, curvature_per_mm, ...: the 10 N path bends more than the 7 N one.
  std::ifstream fits(out / "curvature_fits.csv");
  std::string line;
  std::getline(fits, line);
  std::vector<double> curvature;
  while (std::getline(fits, line)) {
    std::stringstream row(line);
    std::string tendon, tension, kappa;
    std::getline(row, tendon, ',');
    std::getline(row, tension, ',');
    std::getline(row, kappa, ',');
    curvature.push_back(std::stod(kappa));
  }
  ASSERT_EQ(curvature.size(), 3u);
  EXPECT_GT(curvature[2], 1.3 * curvature[1]);
}

TEST(SafePlantCli, SweepRunsEveryCombinationWithinItsOwnLimits) {
  const fs::path out = freshDir("safe_sweep");
  const Result r = runStylet(
      "sweep scenarios/paper/tension_fixed_target_1.yaml --vary safety.max_tension_N=[2,7] "
      "--set outputs.plots=false --out " +
      out.string());
  ASSERT_NE(r.exit_code, 2) << r.output;
  // sweep.csv: run, status, final, rms, max error, final x, y, z, max_tension_N, ...
  std::ifstream csv(out / "sweep.csv");
  std::string header, first, second;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  const auto maxTension = [](const std::string& row) {
    std::stringstream fields(row);
    std::string field;
    for (int i = 0; i <= 8; ++i) std::getline(fields, field, ',');
    return std::stod(field);
  };
  EXPECT_LE(maxTension(first), 2.0 + 1e-12) << first;
  EXPECT_GT(maxTension(second), 2.0) << second;
}

}  // namespace
}  // namespace stylet
