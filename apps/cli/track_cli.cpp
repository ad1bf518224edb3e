#include "apps/cli/commands.hpp"
#include "apps/media/media_module.hpp"

namespace stylet {

void addTrackCommand(CommandLine& cli) {
  struct Options {
    TrackOptions track;
    std::vector<double> plane_point{0, 0, 0}, plane_normal{1, 0, 0}, entry_point{0, 0, 0}, insertion{0, 0, 1},
        weights{-1.0 / 3, -1.0 / 3, -1.0 / 3};
  };
  auto o = std::make_shared<Options>();
  TrackOptions& t = o->track;
  Subcommand track = cli.add(
      "track", "Track the needle's tip in an image folder, a video file or a V4L2 device; CSV of the tip");
  track.option("input", t.input, "Image folder, video file, or device (/dev/video0 or 0)").required();
  track.option("--camera", t.camera_file, "Camera file (stylet camera-calibrate)").required();
  track.option("--view", t.view, "Which camera of the file").showDefault();
  track.option("--out", t.out_file, "CSV to write").showDefault();
  track.option("--fps", t.folder_frames_per_second, "Frame rate of an image folder").showDefault();
  track.option("--max-frames", t.max_frames, "Stop after this many frames (0: all)").showDefault();
  track.option("--max-megapixels", t.max_megapixels, "Refuse frames with more pixels (read from headers)")
      .showDefault();
  track.flag("--allow-short-video", t.allow_short_video,
             "Accept a video that has fewer frames than its container declares (exit 0, a warning)");
  track.option("--plane-point", o->plane_point, 3, "A point of the motion plane, mm");
  track.option("--plane-normal", o->plane_normal, 3, "The motion plane's normal");
  track.option("--entry-point", o->entry_point, 3, "Where the needle enters the phantom, mm");
  track.option("--insertion-direction", o->insertion, 3, "The direction of insertion");
  track.option("--needle-radius", t.sensor.needle_radius_mm, "Needle radius as seen, mm").showDefault();
  track.option("--weights", o->weights, 3, "RGB decomposition weights of the score");
  track.option("--offset", t.sensor.tracker.channel_offset, "Offset of the score").showDefault();
  track.option("--threshold", t.sensor.tracker.threshold, "Needle pixels score above it").showDefault();
  track.option("--min-area", t.sensor.tracker.min_area_px, "Smallest needle component, px").showDefault();
  track.runs([o] {
    const auto vector3 = [](const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
    TrackOptions& options = o->track;
    options.sensor.plane.point_mm = vector3(o->plane_point);
    options.sensor.plane.normal = vector3(o->plane_normal);
    options.sensor.entry_point_mm = vector3(o->entry_point);
    options.sensor.insertion_direction = vector3(o->insertion);
    options.sensor.tracker.channel_weights = {o->weights[0], o->weights[1], o->weights[2]};
    return runMediaCommand([&](const MediaModule& m) { return m.run_track_command(options); });
  });
}

}  // namespace stylet
