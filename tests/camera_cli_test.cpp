// End-to-end tests of the camera commands: a run through the camera sensor, `stylet video`, `stylet
// camera-calibrate` and `stylet track` as a user calls them, their outputs and their errors.

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <vector>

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

// The camera code lives in stylet-media.so, beside the command: a command without it still runs what needs
// no camera, and every camera path says what is missing instead of crashing.
TEST(CameraCli, WithoutItsMediaModuleTheCameraPathsSayWhatIsMissingAndTheRestRuns) {
  if (fs::exists(fs::path(STYLET_INSTALLED_MEDIA_MODULE)))
    GTEST_SKIP() << "an installed " << STYLET_INSTALLED_MEDIA_MODULE << " would be found";
  const fs::path dir = freshDir("camera_no_module");
  fs::create_directories(dir / "bin");
  fs::copy_file(STYLET_BINARY, dir / "bin" / "stylet");
  const std::string lone = (dir / "bin" / "stylet").string() + " ";
  const std::string missing = "stylet-media.so is not installed";
  const auto track = test::shell(lone + "track " + dir.string() +
                                 " --camera scenarios/camera/calibrated/bench_cameras.yaml --out " +
                                 (dir / "track.csv").string());
  EXPECT_EQ(track.exit_code, 1) << track.output;
  EXPECT_NE(track.output.find(missing), std::string::npos) << track.output;
  const auto video = test::shell(lone + "video " + dir.string());
  EXPECT_EQ(video.exit_code, 1) << video.output;
  EXPECT_NE(video.output.find(missing), std::string::npos) << video.output;
  const auto validate = test::shell(lone + "validate scenarios/camera/closed_loop_fixed_target_plus_y.yaml");
  EXPECT_EQ(validate.exit_code, 2) << validate.output;
  EXPECT_NE(validate.output.find("sensor.type"), std::string::npos) << validate.output;
  EXPECT_NE(validate.output.find(missing), std::string::npos) << validate.output;
  const auto run = test::shell(lone + "run scenarios/multibody/closed_loop_fixed_target_plus_y.yaml --out " +
                               (dir / "run").string() + " --set duration_s=0.5 --set outputs.plots=false");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(summary(dir / "run")["state"], "finished");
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

// A grey PNG written row by row (libpng): a large image costs the writer one row of memory, and its file is
// small (uniform rows compress to almost nothing), as an image that makes a decoder allocate gigabytes is.
void writeGreyPng(const fs::path& file, int width, int height) {
  FILE* out = std::fopen(file.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, out);
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<png_byte> row(3 * static_cast<std::size_t>(width), 128);
  for (int y = 0; y < height; ++y) png_write_row(png, row.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(out);
}

// The peak resident memory of a `stylet` command (GNU time's %M, kB) and its result.
std::pair<test::Result, long> runStyletMeasured(const std::string& arguments, const fs::path& dir) {
  const fs::path report = dir / "time.txt";
  const test::Result r =
      test::shell("/usr/bin/time -f %M -o " + report.string() + " " + STYLET_BINARY + " " + arguments);
  long kilobytes = -1;  // the last line (time says "Command exited with non-zero status N" before it)
  std::ifstream in(report);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos)
      kilobytes = std::stol(line);
  return {r, kilobytes};
}

// The documented bound (docs/camera.md): 150 MB plus 10 bytes for each pixel of the budget.
[[maybe_unused]] long memoryBoundKilobytes(double megapixels) {
  return 150'000 + static_cast<long>(10'000 * megapixels);
}

const std::string kReferencePlacement =
    " --reference-corner-mm 0,0,0 --reference-u 1,0,0 --reference-v 0,1,0";

// 144 Mpx in a 0.4 MB file: refused from its header, without decoding (which took 1.3 GB and 48 s).
TEST(CameraCli, AnImageOverThePixelBudgetIsRefusedWithinTheMemoryBound) {
  const fs::path dir = freshDir("huge_image", true);
  fs::create_directories(dir / "views");
  writeGreyPng(dir / "views" / "view.png", 12000, 12000);
  const auto [r, kilobytes] = runStyletMeasured(
      "camera-calibrate --images " + (dir / "views").string() + " --reference " +
          (dir / "views" / "view.png").string() + kReferencePlacement + " --out " + (dir / "c.yaml").string(),
      dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("12000x12000 px (144.0 Mpx) is over the pixel budget of 25.0 Mpx"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "c.yaml"));
#ifndef STYLET_SANITIZED  // the sanitizers' own memory is not the command's
  EXPECT_GT(kilobytes, 0);
  EXPECT_LT(kilobytes, memoryBoundKilobytes(25.0));
#endif
}

// Views are decoded one at a time: many views at the budget cost one view's memory.
TEST(CameraCli, ManyViewsAtTheBudgetStayWithinTheMemoryBound) {
  const fs::path dir = freshDir("many_views", true);
  fs::create_directories(dir / "views");
  for (int i = 0; i < 4; ++i)
    writeGreyPng(dir / "views" / ("view_" + std::to_string(i) + ".png"), 2000, 2000);
  const auto [r, kilobytes] =
      runStyletMeasured("camera-calibrate --max-megapixels 4 --images " + (dir / "views").string() +
                            " --reference " + (dir / "views" / "view_0.png").string() + kReferencePlacement +
                            " --out " + (dir / "c.yaml").string(),
                        dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;  // grey views have no board
  EXPECT_NE(r.output.find("found in 0 of 4 views"), std::string::npos) << r.output;
#ifndef STYLET_SANITIZED
  EXPECT_GT(kilobytes, 0);
  EXPECT_LT(kilobytes, memoryBoundKilobytes(4.0));
#endif
}

// A board search in a 25 Mpx view takes seconds: SIGTERM ends the command there, with 143.
TEST(CameraCli, CameraCalibrateEndsAtOnceOnSigterm) {
  const fs::path dir = freshDir("calibrate_sigterm", true);
  fs::create_directories(dir / "views");
  for (int i = 0; i < 3; ++i)
    writeGreyPng(dir / "views" / ("view_" + std::to_string(i) + ".png"), 5000, 5000);
  const std::string command = std::string(STYLET_BINARY) + " camera-calibrate --images " +
                              (dir / "views").string() + " --reference " +
                              (dir / "views" / "view_0.png").string() + kReferencePlacement + " --out " +
                              (dir / "c.yaml").string();
  // Before, the signal waited for the searches to end, and the command then exited 2 (no board found).
  const auto r = test::shell(command + " 2>&1 & pid=$!; sleep 2; kill -TERM $pid; wait $pid; echo status=$?");
  EXPECT_NE(r.output.find("status=143"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("interrupted; nothing was written"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("found in"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "c.yaml"));
}

TEST(CameraCli, CameraCalibrateNeverWritesOverAnInput) {
  const fs::path dir = freshDir("calibrate_inputs", true);
  fs::create_directories(dir / "views");
  writeGreyPng(dir / "views" / "view.png", 64, 48);
  const auto size = fs::file_size(dir / "views" / "view.png");
  const auto r = runStylet("camera-calibrate --images " + (dir / "views").string() + " --reference " +
                           (dir / "views" / "view.png").string() + kReferencePlacement + " --out " +
                           (dir / "views" / "." / "view.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("would destroy an input"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(dir / "views" / "view.png"), size);
}

}  // namespace
}  // namespace stylet
