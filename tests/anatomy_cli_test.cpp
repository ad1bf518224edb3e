// End-to-end tests of the clinical scenes: the plan, the needle's clearance measured on its whole shape, a
// crossing that fails the run, the host's guard that stops one before the crossing, the constrained MPC
// along the plan keeping every margin (the figures of docs/anatomy.md, on the geometric plant), and the
// drawings of the organs in the path plot and the video.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "apps/camera/image_io.hpp"
#include "apps/run/organ_surfaces_file.hpp"
#include "render/bench_cameras.hpp"
#include "tests/cli_helpers.hpp"

namespace stylet {
namespace {

using test::freshDir;
using test::runStylet;
using test::summary;
namespace fs = std::filesystem;

const std::string kCervix = "scenarios/anatomy/cervix_geometric.yaml";

// The smallest clearance the summary gives an organ, and whether its margin was crossed.
double clearance(const nlohmann::json& s, const std::string& organ) {
  return s["anatomy"]["organs"][organ]["min_clearance_mm"].get<double>();
}
bool crossed(const nlohmann::json& s, const std::string& organ) {
  return s["anatomy"]["organs"][organ]["violated"].get<bool>();
}

TEST(AnatomyCli, ThePlannedPathReachesTheTargetKeepingEveryMarginAsPredicted) {
  const fs::path dir = freshDir("anatomy_plan");
  const auto plan = runStylet("plan " + kCervix + " --out " + (dir / "plan").string());
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir / "plan" / "plan.json"));
  const std::string hole = report["chosen_hole"];
  ASSERT_EQ(report["holes"].size(), 9u);
  const auto run =
      runStylet("run " + (dir / "plan" / "planned.yaml").string() + " --out " + (dir / "run").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json s = summary(dir / "run");
  EXPECT_EQ(s["state"], "finished");
  EXPECT_EQ(s["anatomy"]["entry_hole"], hole);
  EXPECT_FALSE(s["anatomy"]["violation"].get<bool>());
  EXPECT_TRUE(s["anatomy"]["target_reached"].get<bool>());
  EXPECT_LT(s["final_error_mm"].get<double>(), 0.5);
  for (const auto& h : report["holes"]) {
    if (h["hole"] != hole) continue;
    for (const auto& [organ, predicted] : h["organs"].items()) {
      EXPECT_GE(clearance(s, organ), predicted["margin_mm"].get<double>()) << organ;
      EXPECT_NEAR(clearance(s, organ), predicted["predicted_clearance_mm"].get<double>(), 0.5) << organ;
    }
  }
  // clearance.csv, written as the run went: a row a step, a column an organ.
  std::ifstream csv(dir / "run" / "clearance.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,bladder_clearance_mm", 0), 0u) << header;
}

TEST(AnatomyCli, AStraightInsertionCrossesTheSigmoidsMarginAndFailsTheRunNamingIt) {
  const fs::path dir = freshDir("anatomy_straight");
  const auto run =
      runStylet("run " + kCervix +
                " --set reference.type=fixed --set reference.target_mm=[0,0,150]"
                " --set controller.keep_clearance=false --set safety.stop_before_organ_margin=false"
                " --out " +
                dir.string());
  EXPECT_NE(run.exit_code, 0) << run.output;
  const nlohmann::json s = summary(dir);
  EXPECT_EQ(s["state"], "failed");
  EXPECT_TRUE(crossed(s, "sigmoid"));
  EXPECT_LT(clearance(s, "sigmoid"), 2.0);
  EXPECT_NE(s["stop_reason"].get<std::string>().find("sigmoid's margin of 2.000 mm"), std::string::npos)
      << s["stop_reason"];
}

TEST(AnatomyCli, TheHostsGuardStopsAnUnconstrainedControllerBeforeTheMargin) {
  const fs::path dir = freshDir("anatomy_guard");
  const auto run =
      runStylet("run " + kCervix + " --set controller.keep_clearance=false --out " + dir.string());
  const nlohmann::json s = summary(dir);
  EXPECT_EQ(s["state"], "stopped") << run.output;
  EXPECT_TRUE(s["safe_state_reached"].get<bool>());
  EXPECT_FALSE(s["anatomy"]["violation"].get<bool>());
  EXPECT_NE(s["stop_reason"].get<std::string>().find("stopped before crossing small_bowel's margin"),
            std::string::npos)
      << s["stop_reason"];
  std::ifstream events(dir / "events.log");
  const std::string text((std::istreambuf_iterator<char>(events)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("controller.keep_clearance is false"), std::string::npos) << text;
}

TEST(AnatomyCli, WithNoHoleReachingTheTargetThePlanSaysSoPerHoleAndTheRunKeepsEveryMargin) {
  const fs::path dir = freshDir("anatomy_unreachable");
  const std::string scene = "scenarios/anatomy/cervix_unreachable.yaml";
  const auto plan = runStylet("plan " + scene + " --out " + (dir / "plan").string());
  EXPECT_EQ(plan.exit_code, 1) << plan.output;
  EXPECT_NE(plan.output.find("no hole reaches the target"), std::string::npos) << plan.output;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir / "plan" / "plan.json"));
  EXPECT_TRUE(report["chosen_hole"].is_null());
  for (const auto& h : report["holes"]) EXPECT_FALSE(h["reachable"].get<bool>()) << h["hole"];
  EXPECT_FALSE(fs::exists(dir / "plan" / "planned.yaml"));
  // Steering at the target anyway: the constrained MPC halts short of the margins, the guard stops the rest.
  for (const std::string keep : {"true", "false"}) {
    const fs::path run_dir = dir / ("run_" + keep);
    runStylet("run " + scene + " --set controller.keep_clearance=" + keep + " --out " + run_dir.string());
    const nlohmann::json s = summary(run_dir);
    EXPECT_FALSE(s["anatomy"]["violation"].get<bool>()) << keep;
    EXPECT_FALSE(s["anatomy"]["target_reached"].get<bool>()) << keep;
    EXPECT_TRUE(s["safe_state_reached"].get<bool>()) << keep;
    if (keep == "false") {
      EXPECT_EQ(s["state"], "stopped");
    }
  }
}

// The run with video writes its organs' surfaces; the video draws each one translucent in its colour over
// what is behind it (the same frame without organs.csv is the comparison), and the path plot outlines and
// names every organ in 3-D and in both camera planes.
TEST(AnatomyCli, TheVideoAndThePathPlotDrawEveryOrganTranslucentAndNamed) {
  const fs::path dir = freshDir("anatomy_drawings");
  // One second of the run (far from the target: its end is not judged here).
  const auto run =
      runStylet("run " + kCervix +
                " --set duration_s=1 --set anatomy.target_radius_mm=0 --set outputs.video=true --out " +
                (dir / "run").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<OrganDrawing> organs = readOrganSurfaces(dir / "run" / "organs.csv");
  ASSERT_EQ(organs.size(), 4u);
  const char* names[] = {"bladder", "rectum", "sigmoid", "small_bowel"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(organs[i].name, names[i]);
    EXPECT_GT(organs[i].corners_mm.size(), 300u);
  }
  const auto video = [&](const std::string& frames) {
    const auto r = runStylet("video " + (dir / "run").string() + " --out " +
                             (dir / (frames + ".mp4")).string() + " --png " + (dir / frames).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return readImageFile(dir / frames / "frame_00000.png");
  };
  const RgbImage with = video("with_organs");
  fs::rename(dir / "run" / "organs.csv", dir / "organs.csv");
  const RgbImage without = video("without_organs");
  // Inside the bladder's outline, below its name: redder than the bare scene, but not opaque.
  Eigen::Vector3d bladder = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : organs[0].corners_mm) bladder += p;
  bladder /= static_cast<double>(organs[0].corners_mm.size());
  const Eigen::Vector2d at = *benchTopCamera().project(bladder) + Eigen::Vector2d(0.0, 25.0);
  const std::uint8_t* tinted = with.row(static_cast<int>(at.y())) + 3 * static_cast<int>(at.x());
  const std::uint8_t* bare = without.row(static_cast<int>(at.y())) + 3 * static_cast<int>(at.x());
  EXPECT_GT(tinted[0] - tinted[1], bare[0] - bare[1] + 40);
  EXPECT_GT(tinted[1], 0.4 * bare[1]);               // what is behind still shows through
  const std::uint8_t* corner = with.row(5) + 3 * 5;  // far from every organ: untouched
  const std::uint8_t* bare_corner = without.row(5) + 3 * 5;
  EXPECT_EQ(std::vector<int>(corner, corner + 3), std::vector<int>(bare_corner, bare_corner + 3));
  // The path plot: every organ outlined in both camera planes and named.
  std::ifstream script(dir / "run" / "plots.gp");
  const std::string gp((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string block = "$organ" + std::to_string(i + 1);
    for (const char* plane : {"_rings << EOD\n", "_zx << EOD\n", "_zy_margin << EOD\n"}) {
      const std::size_t at_block = gp.find(block + plane);
      ASSERT_NE(at_block, std::string::npos) << block << plane;
      EXPECT_NE(gp.compare(gp.find('\n', at_block) + 1, 3, "EOD"), 0) << block << plane << " is empty";
    }
    EXPECT_NE(gp.find(std::string("'") + names[i] + "' at "), std::string::npos) << names[i];
  }
  EXPECT_TRUE(fs::exists(dir / "run" / "path_3d.png"));
}

}  // namespace
}  // namespace stylet
