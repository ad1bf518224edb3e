#include "render/video_encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

std::filesystem::path tempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "stylet_video_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

RgbImage gradient(int width, int height, int shift) {
  RgbImage image;
  image.resize(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.row(y) + 3 * x;
      p[0] = static_cast<std::uint8_t>((x + shift) % 256);
      p[1] = static_cast<std::uint8_t>(y % 256);
      p[2] = static_cast<std::uint8_t>((x + y) % 256);
    }
  return image;
}

TEST(VideoEncoder, WritesAnMp4ThatDecodesWithTheExpectedFramesSizeAndDuration) {
  const auto file = tempFile("gradient.mp4");
  std::filesystem::remove(file);
  {
    VideoEncoder encoder(file, 320, 240, {20.0, 23});
    for (int i = 0; i < 45; ++i) encoder.addFrame(gradient(320, 240, 4 * i));
    EXPECT_FALSE(std::filesystem::exists(file));  // nothing appears before finish()
    encoder.finish();
  }
  const VideoFacts facts = probeVideo(file);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.frames, 45);
  EXPECT_EQ(facts.width, 320);
  EXPECT_EQ(facts.height, 240);
  EXPECT_NEAR(facts.frames_per_second, 20.0, 1e-6);
  EXPECT_NEAR(facts.duration_s, 45 / 20.0, 0.06);
}

TEST(VideoEncoder, AnUnfinishedVideoLeavesNoFile) {
  const auto file = tempFile("unfinished.mp4");
  std::filesystem::remove(file);
  {
    VideoEncoder encoder(file, 64, 48);
    encoder.addFrame(gradient(64, 48, 0));
    EXPECT_THROW(encoder.addFrame(gradient(32, 48, 0)), VideoError);
  }
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial.mp4"));
}

TEST(VideoEncoder, BadSettingsAndFilesAreClearErrors) {
  EXPECT_THROW(VideoEncoder(tempFile("a.mp4"), 8, 8), VideoError);
  EXPECT_THROW(VideoEncoder(tempFile("b.mp4"), 64, 48, {0.0, 20}), VideoError);
  EXPECT_THROW(VideoEncoder("/nonexistent-folder/c.mp4", 64, 48), VideoError);
  EXPECT_THROW(probeVideo(tempFile("missing.mp4")), VideoError);
}

}  // namespace
}  // namespace stylet
