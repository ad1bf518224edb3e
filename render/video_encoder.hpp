#pragma once
/// @file
/// MP4 files of H.264 video through libavformat and libavcodec (Debian's libavcodec encodes H.264 with
/// libx264), from RGB frames. The file appears only when finish() succeeds: frames go to a temporary file
/// beside it, renamed at the end, and removed if anything fails, so no partial video is left behind.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/rgb_image.hpp"

namespace stylet {

class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoSettings {
  double frames_per_second = 20.0;
  int quality_crf = 20;  ///< x264's constant rate factor: 0 lossless .. 51 worst
};

class VideoEncoder final {
 public:
  /// Opens the encoder for frames of this size (even; an odd size is cropped by one pixel). Throws
  /// VideoError.
  VideoEncoder(const std::filesystem::path& file, int width, int height, const VideoSettings& settings = {});
  ~VideoEncoder();  ///< without finish(): the temporary file is removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Throws VideoError (a frame of another size, an encoder failure).
  void addFrame(const RgbImage& frame);
  /// Flushes, writes the trailer and moves the file into place. Throws VideoError.
  void finish();

 private:
  struct Codec;
  std::filesystem::path file_, partial_;
  std::unique_ptr<Codec> codec_;
  int frames_ = 0;
  bool finished_ = false;
};

struct VideoFacts {
  int frames = 0, width = 0, height = 0;
  double duration_s = 0.0, frames_per_second = 0.0;
  std::string codec;
};

/// Demuxes and decodes a whole video file (through libavformat): what a player would see. Throws VideoError.
VideoFacts probeVideo(const std::filesystem::path& file);

}  // namespace stylet
