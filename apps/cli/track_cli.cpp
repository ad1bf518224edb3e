#include <array>

#include "apps/camera/track_command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"

namespace stylet {

void addTrackCommand(CLI::App& app, int& exit_code) {
  struct Options {
    TrackOptions track;
    std::vector<double> plane_point{0, 0, 0}, plane_normal{1, 0, 0}, entry_point{0, 0, 0}, insertion{0, 0, 1},
        weights{-1.0 / 3, -1.0 / 3, -1.0 / 3};
  };
  auto o = std::make_shared<Options>();
  TrackOptions& t = o->track;
  CLI::App* track = app.add_subcommand(
      "track", "Track the needle's tip in an image folder, a video file or a V4L2 device; CSV of the tip");
  track->add_option("input", t.input, "Image folder, video file, or device (/dev/video0 or 0)")->required();
  track->add_option("--camera", t.camera_file, "Camera file (stylet camera-calibrate)")->required();
  track->add_option("--view", t.view, "Which camera of the file")->capture_default_str();
  track->add_option("--out", t.out_file, "CSV to write")->capture_default_str();
  track->add_option("--fps", t.folder_frames_per_second, "Frame rate of an image folder")
      ->capture_default_str();
  track->add_option("--max-frames", t.max_frames, "Stop after this many frames (0: all)")
      ->capture_default_str();
  track->add_option("--plane-point", o->plane_point, "A point of the motion plane, mm")->expected(3);
  track->add_option("--plane-normal", o->plane_normal, "The motion plane's normal")->expected(3);
  track->add_option("--entry-point", o->entry_point, "Where the needle enters the phantom, mm")->expected(3);
  track->add_option("--insertion-direction", o->insertion, "The direction of insertion")->expected(3);
  track->add_option("--needle-radius", t.sensor.needle_radius_mm, "Needle radius as seen, mm")
      ->capture_default_str();
  track->add_option("--weights", o->weights, "RGB decomposition weights of the score")->expected(3);
  track->add_option("--offset", t.sensor.tracker.channel_offset, "Offset of the score")
      ->capture_default_str();
  track->add_option("--threshold", t.sensor.tracker.threshold, "Needle pixels score above it")
      ->capture_default_str();
  track->add_option("--min-area", t.sensor.tracker.min_area_px, "Smallest needle component, px")
      ->capture_default_str();
  track->callback([o, &exit_code] {
    const auto vector3 = [](const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
    TrackOptions& options = o->track;
    options.sensor.plane.point_mm = vector3(o->plane_point);
    options.sensor.plane.normal = vector3(o->plane_normal);
    options.sensor.entry_point_mm = vector3(o->entry_point);
    options.sensor.insertion_direction = vector3(o->insertion);
    options.sensor.tracker.channel_weights = {o->weights[0], o->weights[1], o->weights[2]};
    exit_code = runTrackCommand(options);
  });
}

}  // namespace stylet
