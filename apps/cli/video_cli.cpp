#include "apps/cli/commands.hpp"
#include "apps/media/media_module.hpp"

namespace stylet {

void addVideoCommand(CommandLine& cli) {
  auto o = std::make_shared<VideoOptions>();
  Subcommand video = cli.add("video", "Make an MP4 of a finished run (scenarios with outputs.video: true)");
  video.option("run_dir", o->run_dir, "Run folder").required();
  video.option("--out", o->out_file, "Video file (default RUN_DIR/video.mp4)");
  video.option("--camera", o->camera_file, "Camera file to film with (default: the bench's)").existingFile();
  video.option("--view", o->view, "Which camera of it (1 = top, 2 = side)").showDefault();
  video.option("--fps", o->frames_per_second, "Frame rate (default: real time)");
  video.option("--png", o->png_dir, "Also write every frame as PNG into this folder");
  video.runs([o] { return runMediaCommand([&](const MediaModule& m) { return m.run_video_command(*o); }); });
}

}  // namespace stylet
