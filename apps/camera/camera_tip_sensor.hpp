#pragma once
/// @file
/// The tip sensor of the paper's bench: the plant's shape rendered through the true cameras every frame (at
/// the camera's frame rate, with its latency, pixel noise and motion blur), the tracker on each frame, and
/// the tip located on the motion plane (one view, planar runs) or triangulated (two views, 3-D), with the
/// cameras the tracker believes in (a calibrated camera file, or the true cameras). A lost tip is an invalid
/// reading, never a guess.

#include <memory>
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
  TrackerSettings tracker;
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

/// Loads the cameras a camera sensor needs (files or the bench's defaults) and makes it. Throws
/// std::runtime_error naming the file and the problem.
std::unique_ptr<CameraTipSensor> makeCameraTipSensor(const CameraSensorSettings& settings);

}  // namespace stylet
