#pragma once
/// @file
/// `stylet track INPUT --camera FILE`: the camera sensor's tracker on recorded or live frames, so bench
/// recordings go through the same code as the synthetic camera. INPUT is a folder of images (sorted by
/// name), a video file, or a V4L2 device (/dev/videoN, or its number), read through OpenCV's VideoCapture.
/// Writes a CSV (frame, time, status, tip pixel, axis, tip in mm on the motion plane) as it goes.

#include <string>

#include "sensing/camera_tip_sensor.hpp"

namespace stylet {

struct TrackOptions {
  std::string input;
  std::string camera_file;
  int view = 1;
  std::string out_file = "track.csv";
  double folder_frames_per_second = 30.0;  ///< times of an image folder's frames
  long max_frames = 0;                     ///< 0: all (a device: until interrupted)
  double max_megapixels = 25.0;            ///< pixel budget of a frame, checked before decoding
  bool allow_short_video = false;          ///< a video with fewer frames than it declares is not an error
  CameraSensorSettings sensor;             ///< tracker, motion plane, entry point, needle radius
};

/// 0 all frames read, 1 the output failed, 2 bad input (no camera file, an input that cannot be opened, a
/// frame of another size or over the budget, a video with fewer frames than it declares).
int runTrackCommand(const TrackOptions& options);

}  // namespace stylet
