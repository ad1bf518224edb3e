#pragma once
/// @file
/// The tip sensor of the paper's bench: the plant's shape rendered through the true cameras every frame (at
/// the camera's frame rate, with its latency, pixel noise and motion blur), the tracker on each frame, and
/// the tip located on the motion plane (one view, planar runs) or triangulated (two views, 3-D), with the
/// cameras the tracker believes in (a calibrated camera file, or the true cameras). A lost tip is an invalid
/// reading, never a guess.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera_model.hpp"
#include "simulation/tip_sensor.hpp"
#include "tracking/tip_localization.hpp"
#include "tracking/tip_tracker.hpp"

namespace stylet {

struct CameraSensorSettings {
  int views = 1;  ///< 1: the top camera, tip on the motion plane; 2: top and side, triangulated
  std::string true_camera_file;  ///< the cameras that render; empty: the bench's (render/bench_cameras.hpp)
  std::string camera_file;       ///< the cameras the tracker uses; empty: the true ones
  double frame_rate_hz = 30.0;
  int latency_frames = 1;      ///< a frame reaches the controller this many frame periods after its exposure
  int exposure_subframes = 1;  ///< > 1: motion blur, the mean of this many renders over the exposure
  double exposure_s = 0.01;
  double pixel_noise_std = 2.0;  ///< 8-bit levels
  std::uint64_t seed = 1;
  double max_lost_s = 0.5;  ///< a lost tip for longer stops the run safely
  MotionPlane plane;
  Eigen::Vector3d entry_point_mm = Eigen::Vector3d::Zero();  ///< where the needle enters the phantom
  Eigen::Vector3d insertion_direction =
      Eigen::Vector3d::UnitZ();  ///< the tip is the needle's end farthest along it
  double needle_radius_mm = 0.65;
  int tracking_window_px = 128;  ///< side of the square around the last tip that a frame computes; 0: all
  TrackerSettings tracker;

  /// Its `sensor` keys (apps/scenario/settings_keys.hpp); defaults are the initialisers above.
  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = CameraSensorSettings;
    k.integer(
         "views", &S::views, "",
         "1: the webcam above the phantom, the tip located on the motion plane (planar runs, u_y = 0, as "
         "the paper's experiments); 2: that webcam and one from the side, the tip triangulated (3-D).")
        .within(1, 2);
    k.file("true_camera_file", &S::true_camera_file,
           "Camera file (stylet-camera/1) of the cameras that render the frames; empty: the bench's "
           "(640x480, 60 "
           "degree view, 210 mm away, mild barrel distortion).");
    k.file("camera_file", &S::camera_file,
           "Camera file the tracker uses, e.g. one written by `stylet camera-calibrate`; empty: the true "
           "cameras "
           "(perfect calibration).");
    k.number("frame_rate_hz", &S::frame_rate_hz, "Hz", "Camera frame rate.").within(0.1, 1000);
    k.integer("latency_frames", &S::latency_frames, "frames",
              "A frame reaches the controller this many frame periods after its exposure ended; the latency "
              "(latency_frames / frame_rate_hz) must be shorter than the run and at most max_lost_s.")
        .within(0, 100);
    k.integer("exposure_subframes", &S::exposure_subframes, "",
              "Motion blur: each frame is the mean of this many renders over the exposure (1: none).")
        .within(1, 16);
    k.number("exposure_s", &S::exposure_s, "s",
             "Exposure time, ending at the frame's time stamp (matters with exposure_subframes > 1).")
        .within(0, 1);
    k.number("pixel_noise_std", &S::pixel_noise_std, "8-bit levels",
             "Gaussian noise added to every channel of every pixel.")
        .within(0, 100);
    k.integer("seed", &S::seed, "", "Random seed; equal seeds give equal runs.").atLeast(0);
    k.number("max_lost_s", &S::max_lost_s, "s",
             "A tip the tracker has lost (no needle, several candidates, outside the image) for longer than "
             "this stops the run safely.")
        .above(0);
    k.vector3(
        "plane_point_mm", [](auto& s) -> auto& { return s.plane.point_mm; }, "mm",
        "A point of the plane the needle moves in (one view).");
    k.vector3(
        "plane_normal", [](auto& s) -> auto& { return s.plane.normal; }, "",
        "Normal of that plane (one view); the default is the paper's planar motion, x = 0.");
    k.vector3("entry_point_mm", &S::entry_point_mm, "mm",
              "Where the needle enters the phantom (the template hole).");
    k.vector3(
        "insertion_direction", &S::insertion_direction, "",
        "The direction of insertion at the entry point: the tip is the needle's end farthest along it as "
        "each camera sees it.");
    k.number("needle_radius_mm", &S::needle_radius_mm, "mm",
             "Outer radius of the needle as the camera sees it (corrects for its end face).")
        .within(0.01, 10);
    k.integer(
         "tracking_window_px", &S::tracking_window_px, "px",
         "Side of the square around each view's last tracked tip that a frame renders, noises and "
         "tracks (the rest of the frame is not computed: the tracker reads nothing else); a tip not "
         "found well inside it is looked for in the whole frame, as are the first frame, the one after a "
         "loss and frames with motion blur (exposure_subframes > 1). 0: every frame whole.")
        .within(0, 100000);
    k.vector3(
         "tracker.channel_weights", [](auto& s) -> auto& { return s.tracker.channel_weights; }, "",
         "RGB decomposition: score = channel_offset + weights . (r, g, b) in 8-bit levels; the default "
         "scores darkness (a dark needle in a light phantom).")
        .within(-10, 10);
    k.number(
         "tracker.channel_offset", [](auto& s) -> auto& { return s.tracker.channel_offset; }, "8-bit levels",
         "Offset of the score.")
        .within(-2550, 2550);
    k.number(
         "tracker.threshold", [](auto& s) -> auto& { return s.tracker.threshold; }, "8-bit levels",
         "Pixels scoring above it are needle.")
        .above(0)
        .below(255);
    k.integer(
         "tracker.opening_radius_px", [](auto& s) -> auto& { return s.tracker.opening_radius_px; }, "px",
         "Morphological opening of the mask (0: none).")
        .within(0, 10);
    k.integer(
         "tracker.min_area_px", [](auto& s) -> auto& { return s.tracker.min_area_px; }, "px",
         "Smaller components are noise.")
        .within(1, 1e6);
    k.number(
         "tracker.max_gap_px", [](auto& s) -> auto& { return s.tracker.max_gap_px; }, "px",
         "Pieces of one needle (hidden in between) may be this far apart.")
        .within(0, 1e4);
    k.number(
         "tracker.border_margin_px", [](auto& s) -> auto& { return s.tracker.border_margin_px; }, "px",
         "A tip this close to the image border counts as outside the image (lost).")
        .within(0, 1e3);
    k.number(
         "tracker.axis_length_px", [](auto& s) -> auto& { return s.tracker.axis_length_px; }, "px",
         "Length of needle behind the tip used for its axis and the sub-pixel end.")
        .within(6, 200);
  }
};

class CameraTipSensor final : public TipSensor {
 public:
  /// `true_cameras` render, `tracker_cameras` locate; both hold at least settings.views cameras.
  CameraTipSensor(const CameraSensorSettings& settings, std::vector<Camera> true_cameras,
                  std::vector<Camera> tracker_cameras);
  ~CameraTipSensor() override;
  void reset() override;
  bool needsShape() const override { return true; }
  SensorReading observe(const Measurement& truth, const PlantShape& shape, double time_s) override;

 private:
  struct State;
  CameraSensorSettings settings_;
  std::unique_ptr<State> state_;
};

/// The cameras that render the frames and the cameras the tracker believes in, per view.
struct CameraSets {
  std::vector<Camera> true_cameras, tracker_cameras;
};

/// Reads sensor.true_camera_file (or takes the bench's cameras) and sensor.camera_file (or the true ones).
/// Throws CameraFileError.
CameraSets readCameraSets(const CameraSensorSettings& settings);

/// What makes these cameras unusable with these settings, as the sensor would find at its set-up: too few
/// cameras for the views, image sizes that differ between the two files, a camera that does not see the
/// insertion direction at the entry point.
std::optional<std::string> cameraSetupProblem(const CameraSensorSettings& settings,
                                              const std::vector<Camera>& true_cameras,
                                              const std::vector<Camera>& tracker_cameras);

/// Loads the cameras a camera sensor needs (files or the bench's defaults) and makes it. Throws
/// std::runtime_error naming the file and the problem.
std::unique_ptr<CameraTipSensor> makeCameraTipSensor(const CameraSensorSettings& settings);

/// Checks the settings across keys and reads their camera files, so a broken one is reported with the
/// scenario's other problems: each problem to `problem(key, what)`. Normalises the plane's normal. False when
/// there was a problem.
bool checkCameraSensorSettings(
    CameraSensorSettings& settings,
    const std::function<void(const std::string& key, const std::string& what)>& problem);

}  // namespace stylet
