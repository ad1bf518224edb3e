// End-to-end tests of the camera commands: a run through the camera sensor, `stylet video`, `stylet
// camera-calibrate` and `stylet track` as a user calls them, their outputs and their errors.

#include <gtest/gtest.h>

#include "render/video_encoder.hpp"
#include "tests/cli_helpers.hpp"

namespace stylet {
namespace {

using test::freshDir;
using test::runStylet;
using test::summary;
namespace fs = std::filesystem;

// A short closed loop on the multibody plant through the calibrated webcam, recording video. Made once per
// test process, in a folder of the test's own (ctest runs the cases in parallel processes).
const fs::path& cameraRun() {
  static const fs::path out = [] {
    const fs::path dir = freshDir(std::string("camera_run_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto r =
        runStylet("run scenarios/camera/closed_loop_fixed_target_plus_y.yaml --out " + dir.string() +
                  " --set duration_s=1.5 --set outputs.video=true --set outputs.plots=false");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir;
  }();
  return out;
}

TEST(CameraCli, ARunThroughTheCameraLogsTheTrackedAndTheTrueTip) {
  const auto s = summary(cameraRun());
  EXPECT_EQ(s["state"], "finished");
  EXPECT_EQ(s["sensor"]["type"], "camera");
  EXPECT_EQ(s["sensor"]["invalid_steps"], 0);
  EXPECT_LT(s["sensor"]["rms_error_mm"].get<double>(), 0.2);
  std::ifstream log(cameraRun() / "log.csv");
  std::string header, row;
  std::getline(log, header);
  std::getline(log, row);
  EXPECT_NE(header.find("sensor_status,sensor_latency_s,sensed_true_x_mm"), std::string::npos) << header;
  EXPECT_NE(row.find(",tracked,"), std::string::npos) << row;
}

TEST(CameraCli, APlantWithoutAShapeCannotBeFilmedAndSaysSo) {
  const fs::path out = freshDir("camera_no_shape");
  const auto r = runStylet("run scenarios/examples/minimal_driver_fixed_target.yaml --out " + out.string() +
                           " --set sensor.type=camera --set outputs.plots=false");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the plant reports no shape"), std::string::npos) << r.output;
  EXPECT_EQ(summary(out)["state"], "stopped");
}

TEST(CameraCli, OutputsVideoWritesAnMp4OfEveryStep) {
  const VideoFacts facts = probeVideo(cameraRun() / "video.mp4");
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.frames, 31);  // steps 0..30 of 1.5 s at 0.05 s
  EXPECT_EQ(facts.width, 640);
  EXPECT_EQ(facts.height, 600);  // the camera's 480 rows and the plot strip
  EXPECT_NEAR(facts.duration_s, 31 * 0.05, 0.06);
}

TEST(CameraCli, VideoOfAnotherViewAndItsPngFrames) {
  const fs::path out = freshDir("video_side", true);
  const auto r =
      runStylet("video " + cameraRun().string() + " --out " + (out / "side.mp4").string() +
                " --camera scenarios/camera/calibrated/bench_cameras.yaml --view 2 --fps 10 --png " +
                (out / "frames").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(probeVideo(out / "side.mp4").frames, 31);
  EXPECT_NEAR(probeVideo(out / "side.mp4").duration_s, 3.1, 0.15);
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_00030.png"));
}

TEST(CameraCli, VideoOfARunWithoutShapesSaysWhatToRerun) {
  const fs::path out = freshDir("video_no_shapes");
  ASSERT_EQ(runStylet("run scenarios/paper/fixed_target_1.yaml --out " + out.string() +
                      " --set outputs.plots=false")
                .exit_code,
            0);
  const auto r = runStylet("video " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no shapes.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outputs.video=true"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_EQ(runStylet("video " + (out / "missing").string()).exit_code, 2);
}

TEST(CameraCli, AVideoOfATruncatedRunIsAClearErrorAndNoFile) {
  const fs::path out = freshDir("video_truncated", true);
  for (const char* name : {"log.csv", "shapes.csv", "summary.json"}) fs::copy(cameraRun() / name, out / name);
  // Cut shapes.csv in the middle of a line, as a killed run would.
  const auto size = fs::file_size(out / "shapes.csv");
  fs::resize_file(out / "shapes.csv", size / 2);
  const auto r = runStylet("video " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shapes.csv:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cut off"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_FALSE(fs::exists(out / "video.mp4.partial.mp4"));
  EXPECT_EQ(runStylet("video " + cameraRun().string() + " --out " + (out / "x.avi").string()).exit_code, 2);
}

TEST(CameraCli, CameraCalibrateWritesAFileTheSensorLoads) {
  const fs::path out = freshDir("camera_calibrate", true);
  const auto r =
      runStylet("camera-calibrate --cameras 1 --board-views 8 --out " + (out / "top.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("RMS reprojection"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fx_px"), std::string::npos) << r.output;
  const auto v =
      runStylet("validate scenarios/camera/closed_loop_fixed_target_plus_y.yaml --set sensor.camera_file=" +
                (out / "top.yaml").string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  // A board whose two ends look alike, and a bad size, are refused before anything is rendered.
  EXPECT_EQ(runStylet("camera-calibrate --board 8x6 --out " + (out / "b.yaml").string()).exit_code, 2);
  EXPECT_EQ(runStylet("camera-calibrate --board nine --out " + (out / "b.yaml").string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(out / "b.yaml"));
}

TEST(CameraCli, TrackReadsAVideoFileAndRefusesBadInput) {
  const fs::path out = freshDir("track_cli", true);
  // The run's own video has overlays and a plot strip: not the camera's frame size.
  auto r =
      runStylet("track " + (cameraRun() / "video.mp4").string() +
                " --camera scenarios/camera/calibrated/bench_cameras.yaml --out " + (out / "t.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("640x600 px; the camera file says 640x480"), std::string::npos) << r.output;
  r = runStylet("track " + out.string() + " --camera scenarios/camera/calibrated/bench_cameras.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no image files"), std::string::npos) << r.output;
  r = runStylet("track /dev/video97 --camera scenarios/camera/calibrated/bench_cameras.yaml");
  EXPECT_EQ(r.exit_code, 2);
  r = runStylet("track " + out.string());  // no --camera
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace stylet
