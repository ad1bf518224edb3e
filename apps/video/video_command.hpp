#pragma once
/// @file
/// `stylet video RUN_DIR`: replays a finished run (its log.csv and the shapes.csv that outputs.video records)
/// through a camera into an H.264 MP4 with overlays (video_overlay.hpp), optionally also as PNG frames.

#include <string>

namespace stylet {

struct VideoOptions {
  std::string run_dir;
  std::string out_file;            ///< empty: RUN_DIR/video.mp4
  std::string camera_file;         ///< empty: the bench's cameras
  int view = 1;                    ///< which camera of the file (1 = top)
  double frames_per_second = 0.0;  ///< 0: real time, one frame per logged step
  std::string png_dir;             ///< non-empty: also every frame as PNG here
  bool progress = true;
};

/// Makes the video; throws with a message naming what is missing (and what to re-run) or what failed.
void makeRunVideo(const VideoOptions& options);

/// The command: 0 written, 1 writing failed, 2 bad input (a run folder without what the video needs).
int runVideoCommand(const VideoOptions& options);

}  // namespace stylet
