#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/video/video_command.hpp"

namespace stylet {

void addVideoCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VideoOptions>();
  CLI::App* video =
      app.add_subcommand("video", "Make an MP4 of a finished run (scenarios with outputs.video: true)");
  video->add_option("run_dir", o->run_dir, "Run folder")->required();
  video->add_option("--out", o->out_file, "Video file (default RUN_DIR/video.mp4)");
  video->add_option("--camera", o->camera_file, "Camera file to film with (default: the bench's)")
      ->check(CLI::ExistingFile);
  video->add_option("--view", o->view, "Which camera of it (1 = top, 2 = side)")->capture_default_str();
  video->add_option("--fps", o->frames_per_second, "Frame rate (default: real time)");
  video->add_option("--png", o->png_dir, "Also write every frame as PNG into this folder");
  video->callback([o, &exit_code] { exit_code = runVideoCommand(*o); });
}

}  // namespace stylet
