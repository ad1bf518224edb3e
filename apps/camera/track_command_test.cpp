#include "apps/camera/track_command.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "apps/camera/image_io.hpp"
#include "common/checked_output.hpp"
#include "render/bench_cameras.hpp"
#include "render/bench_scene.hpp"
#include "render/osmesa_renderer.hpp"
#include "render/video_encoder.hpp"
#include "tracking/camera_file.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

// A recording made by the renderer: the needle advancing 10 mm a frame along a gentle arc toward +y.
class TrackRecording : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder a test: ctest runs the cases in parallel processes.
    dir_ =
        fs::temp_directory_path() /
        ("stylet_track_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "frames");
    const Camera camera = benchTopCamera();
    writeFileAtomically(dir_ / "camera.yaml", cameraFileText({{camera}, {{}}}, "the true bench camera"));
    OsMesaRenderer renderer(camera);
    VideoEncoder video(dir_ / "recording.mp4", camera.intrinsics.width_px, camera.intrinsics.height_px,
                       {30.0, 12});
    RgbImage frame;
    for (int i = 0; i < kFrames; ++i) {
      const double length = 40.0 + 10.0 * i, kappa = 1.5e-3;
      std::vector<Eigen::Vector3d> needle{{0, 0, -150}};
      for (int j = 0; j <= 60; ++j) {
        const double s = length * j / 60.0;
        needle.emplace_back(0.0, (1.0 - std::cos(kappa * s)) / kappa, std::sin(kappa * s) / kappa);
      }
      tips_.push_back(needle.back());
      Scene scene;
      addBenchFixtures(scene);
      addCameraNeedle(scene, needle, 0.65);
      renderer.render(scene, frame);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.png", i);
      writePngFile(dir_ / "frames" / name, frame);
      video.addFrame(frame);
    }
    video.finish();
  }

  // Rows of the CSV: the tip in mm per frame, or nothing where it was lost.
  std::vector<std::optional<Eigen::Vector3d>> trackedTips(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::optional<Eigen::Vector3d>> tips;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      std::string cell;
      while (std::getline(row, cell, ',')) cells.push_back(cell);
      if (cells.size() >= 10 && cells[2] == "found")
        tips.push_back(Eigen::Vector3d(std::stod(cells[7]), std::stod(cells[8]), std::stod(cells[9])));
      else
        tips.push_back(std::nullopt);
    }
    return tips;
  }

  void expectTracked(const std::string& input, double tolerance_mm) {
    TrackOptions options;
    options.input = input;
    options.camera_file = (dir_ / "camera.yaml").string();
    options.out_file = (dir_ / "track.csv").string();
    ASSERT_EQ(runTrackCommand(options), 0);
    const auto tracked = trackedTips(options.out_file);
    ASSERT_EQ(tracked.size(), tips_.size());
    for (std::size_t i = 0; i < tips_.size(); ++i) {
      ASSERT_TRUE(tracked[i]) << "frame " << i;
      EXPECT_LT((*tracked[i] - tips_[i]).norm(), tolerance_mm) << "frame " << i;
    }
  }

  static constexpr int kFrames = 12;
  fs::path dir_;
  std::vector<Eigen::Vector3d> tips_;
};

TEST_F(TrackRecording, AnImageFolderIsTrackedToATenthOfAMillimetre) {
  expectTracked((dir_ / "frames").string(), 0.12);
}

TEST_F(TrackRecording, AVideoFileIsTrackedThroughItsCompression) {
  expectTracked((dir_ / "recording.mp4").string(), 0.3);
}

TEST_F(TrackRecording, BadInputIsAClearError) {
  TrackOptions options;
  options.camera_file = (dir_ / "camera.yaml").string();
  options.out_file = (dir_ / "bad.csv").string();
  options.input = (dir_ / "no_such_file.mp4").string();
  EXPECT_EQ(runTrackCommand(options), 2);
  options.input = (dir_ / "camera.yaml").string();  // not a video
  EXPECT_EQ(runTrackCommand(options), 2);
  options.input = (dir_ / "frames").string();
  options.camera_file = (dir_ / "missing.yaml").string();
  EXPECT_EQ(runTrackCommand(options), 2);
  options.camera_file = (dir_ / "camera.yaml").string();
  options.sensor.plane.normal = Eigen::Vector3d::Zero();
  EXPECT_EQ(runTrackCommand(options), 2);
}

// A copy of the recording cut at `fraction` of its bytes, as a recorder that died would leave it (the index
// stays: the encoder writes it before the frames).
fs::path truncatedCopy(const fs::path& video, const fs::path& out, double fraction) {
  std::ifstream in(video, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(static_cast<std::size_t>(fraction * static_cast<double>(bytes.size())));
  std::ofstream(out, std::ios::binary) << bytes;
  return out;
}

TEST_F(TrackRecording, ATruncatedVideoIsReportedNotTakenAsRead) {
  TrackOptions options;
  options.camera_file = (dir_ / "camera.yaml").string();
  options.out_file = (dir_ / "track.csv").string();
  options.input = truncatedCopy(dir_ / "recording.mp4", dir_ / "cut.mp4", 0.9).string();
  testing::internal::CaptureStderr();
  EXPECT_EQ(runTrackCommand(options), 2);
  const std::string error = testing::internal::GetCapturedStderr();
  EXPECT_NE(error.find("of the 12 frames its container declares could be read"), std::string::npos) << error;
  const std::size_t rows = trackedTips(options.out_file).size();  // what was read is kept
  EXPECT_GT(rows, 0u);
  EXPECT_LT(rows, static_cast<std::size_t>(kFrames));
  options.allow_short_video = true;
  EXPECT_EQ(runTrackCommand(options), 0);
  options.allow_short_video = false;
  options.max_frames = static_cast<long>(rows);  // asked for no more than could be read
  EXPECT_EQ(runTrackCommand(options), 0);
}

TEST_F(TrackRecording, TheOutputCannotBeAnInput) {
  TrackOptions options;
  options.camera_file = (dir_ / "camera.yaml").string();
  options.input = (dir_ / "frames").string();
  const std::string frame = (dir_ / "frames" / "frame_003.png").string();
  const auto before = fs::file_size(frame);
  for (const std::string& out :
       {frame, (dir_ / "frames" / ".." / "camera.yaml").string(), (dir_ / "frames").string()}) {
    options.out_file = out;
    testing::internal::CaptureStderr();
    EXPECT_EQ(runTrackCommand(options), 2) << out;
    const std::string error = testing::internal::GetCapturedStderr();
    EXPECT_NE(error.find("would destroy an input"), std::string::npos) << error;
  }
  fs::create_symlink(dir_ / "camera.yaml", dir_ / "link.csv");
  options.out_file = (dir_ / "link.csv").string();
  EXPECT_EQ(runTrackCommand(options), 2);
  EXPECT_EQ(fs::file_size(frame), before);
  EXPECT_TRUE(readCameraFile(dir_ / "camera.yaml").cameras.size() == 1);
}

// A frame's header is read before it is decoded: a file of another size than the camera's is refused
// without allocating for its pixels.
TEST_F(TrackRecording, AFrameOfAnotherSizeIsRefusedFromItsHeader) {
  RgbImage small;
  small.resize(320, 240);
  writePngFile(dir_ / "frames" / "frame_005.png", small);
  TrackOptions options;
  options.camera_file = (dir_ / "camera.yaml").string();
  options.input = (dir_ / "frames").string();
  options.out_file = (dir_ / "track.csv").string();
  testing::internal::CaptureStderr();
  EXPECT_EQ(runTrackCommand(options), 2);
  const std::string error = testing::internal::GetCapturedStderr();
  EXPECT_NE(error.find("frame_005.png: 320x240 px; the camera file says 640x480"), std::string::npos)
      << error;
  EXPECT_EQ(trackedTips(options.out_file).size(), 5u);
}

}  // namespace
}  // namespace stylet
