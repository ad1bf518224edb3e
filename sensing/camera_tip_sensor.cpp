#include "sensing/camera_tip_sensor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "render/bench_cameras.hpp"
#include "render/bench_scene.hpp"
#include "render/frame_effects.hpp"
#include "render/osmesa_renderer.hpp"
#include "tracking/camera_file.hpp"

namespace stylet {
namespace {

struct ShapeSample {
  double time_s = 0.0;
  std::vector<Eigen::Vector3d> centerline_mm;
};

// Far back along the insertion as the image shows it (from two nearby points: a far point's distorted
// projection is meaningless), so that the tip is the needle's end farthest from it. None when the camera
// does not see the insertion direction at the entry point.
std::optional<Eigen::Vector2d> pixelBehindTheNeedle(const CameraSensorSettings& settings,
                                                    const Camera& camera) {
  const auto entry = camera.project(settings.entry_point_mm);
  const auto ahead =
      camera.project(settings.entry_point_mm + 10.0 * settings.insertion_direction.normalized());
  if (!entry || !ahead || (*ahead - *entry).norm() < 1e-6) return std::nullopt;
  return *entry - 5000.0 * (*ahead - *entry).normalized();
}

}  // namespace

std::optional<std::string> cameraSetupProblem(const CameraSensorSettings& settings,
                                              const std::vector<Camera>& true_cameras,
                                              const std::vector<Camera>& tracker_cameras) {
  if (settings.views < 1 || settings.views > 2) return "views must be 1 or 2";
  const std::size_t views = static_cast<std::size_t>(settings.views);
  if (true_cameras.size() < views || tracker_cameras.size() < views)
    return std::to_string(views) + " view(s) need as many cameras in the camera files";
  for (std::size_t i = 0; i < views; ++i) {
    const CameraIntrinsics& rendered = true_cameras[i].intrinsics;
    const CameraIntrinsics& believed = tracker_cameras[i].intrinsics;
    if (rendered.width_px != believed.width_px || rendered.height_px != believed.height_px)
      return "camera " + std::to_string(i + 1) + " renders " + std::to_string(rendered.width_px) + "x" +
             std::to_string(rendered.height_px) + " px but the tracker's camera file says " +
             std::to_string(believed.width_px) + "x" + std::to_string(believed.height_px) + " px";
    for (const Camera* camera : {&true_cameras[i], &tracker_cameras[i]}) {
      if (!pixelBehindTheNeedle(settings, *camera))
        return "camera " + camera->name + " does not see the insertion direction at the entry point " +
               "(sensor.entry_point_mm, sensor.insertion_direction)";
    }
  }
  return std::nullopt;
}

CameraSets readCameraSets(const CameraSensorSettings& settings) {
  CameraSets sets;
  sets.true_cameras = settings.true_camera_file.empty()
                          ? std::vector<Camera>{benchTopCamera(), benchSideCamera()}
                          : readCameraFile(settings.true_camera_file).cameras;
  sets.tracker_cameras =
      settings.camera_file.empty() ? sets.true_cameras : readCameraFile(settings.camera_file).cameras;
  return sets;
}

struct CameraTipSensor::State {
  std::vector<Camera> true_cameras, tracker_cameras;
  std::vector<std::unique_ptr<OsMesaRenderer>> renderers;
  std::vector<TipTracker> trackers;
  std::vector<Eigen::Vector2d> behind_px;  ///< per view: a pixel far behind the needle's base
  std::vector<std::optional<Eigen::Vector2d>> last_tip_px;  ///< per view: where the last frame found it
  std::vector<RgbImage> frames;
  RgbImage sub_frame;
  FrameAverager averager;
  PixelNoise noise;
  Scene scene;
  std::size_t needle = 0;            ///< the needle's tube in `scene`
  std::vector<ShapeSample> history;  ///< oldest first; entries reused
  std::size_t history_size = 0;
  std::vector<Eigen::Vector3d> interpolated;
  double radius_mm = 0.65;
  long last_frame = std::numeric_limits<long>::min();
  SensorReading last_reading;

  State(const CameraSensorSettings& s, std::vector<Camera> truth, std::vector<Camera> believed)
      : true_cameras(std::move(truth)),
        tracker_cameras(std::move(believed)),
        noise(s.pixel_noise_std, s.seed) {}

  void remember(double time_s, const PlantShape& shape, double keep_s) {
    // Drop what no frame can need any more, keeping one sample older than the window to interpolate from.
    std::size_t drop = 0;
    while (drop + 1 < history_size && history[drop + 1].time_s < time_s - keep_s) ++drop;
    if (drop > 0) {
      std::rotate(history.begin(), history.begin() + static_cast<long>(drop),
                  history.begin() + static_cast<long>(history_size));
      history_size -= drop;
    }
    if (history_size == history.size()) history.emplace_back();
    ShapeSample& sample = history[history_size++];
    sample.time_s = time_s;
    sample.centerline_mm.assign(shape.centerline_mm.begin(), shape.centerline_mm.end());
    radius_mm = shape.centerline_radius_mm;
  }

  // The centerline at a time: linear between the samples either side (the nearer one when their point counts
  // differ, as a growing traced path's do); the plant is at rest before the first sample.
  const std::vector<Eigen::Vector3d>& centerlineAt(double time_s) {
    if (time_s <= history[0].time_s || history_size == 1) return history[0].centerline_mm;
    std::size_t i = 1;
    while (i < history_size && history[i].time_s < time_s) ++i;
    if (i == history_size) return history[history_size - 1].centerline_mm;
    const ShapeSample &a = history[i - 1], &b = history[i];
    const double w = (time_s - a.time_s) / std::max(1e-12, b.time_s - a.time_s);
    if (a.centerline_mm.size() != b.centerline_mm.size()) return w < 0.5 ? a.centerline_mm : b.centerline_mm;
    interpolated.resize(a.centerline_mm.size());
    for (std::size_t p = 0; p < interpolated.size(); ++p)
      interpolated[p] = (1.0 - w) * a.centerline_mm[p] + w * b.centerline_mm[p];
    return interpolated;
  }

  // The bench is built once; each frame only moves the needle (its points' storage is kept).
  void renderView(std::size_t view, const std::vector<Eigen::Vector3d>& centerline, RgbImage& into,
                  const ImageRegion* window = nullptr) {
    if (scene.tubes.empty()) {
      addBenchFixtures(scene);
      addCameraNeedle(scene, centerline, radius_mm);
      needle = scene.tubes.size() - 1;
    }
    scene.tubes[needle].points_mm.assign(centerline.begin(), centerline.end());
    scene.tubes[needle].radius_mm = radius_mm > 0.0 ? radius_mm : scene.tubes[needle].radius_mm;
    renderers[view]->render(scene, into, window);
  }
};

CameraTipSensor::CameraTipSensor(const CameraSensorSettings& settings, std::vector<Camera> true_cameras,
                                 std::vector<Camera> tracker_cameras)
    : settings_(settings),
      state_(std::make_unique<State>(settings, std::move(true_cameras), std::move(tracker_cameras))) {
  State& s = *state_;
  if (auto problem = cameraSetupProblem(settings, s.true_cameras, s.tracker_cameras))
    throw std::invalid_argument("camera sensor: " + *problem);
  const std::size_t views = static_cast<std::size_t>(settings.views);
  for (std::size_t i = 0; i < views; ++i) {
    s.renderers.push_back(std::make_unique<OsMesaRenderer>(s.true_cameras[i]));
    s.trackers.emplace_back(settings.tracker);
    s.behind_px.push_back(*pixelBehindTheNeedle(settings, s.tracker_cameras[i]));
  }
  s.last_tip_px.assign(views, std::nullopt);
  s.frames.resize(views);
}

CameraTipSensor::~CameraTipSensor() = default;

void CameraTipSensor::reset() {
  State& s = *state_;
  s.history_size = 0;
  s.noise.reset();
  s.last_frame = std::numeric_limits<long>::min();
  s.last_reading = {};
  std::fill(s.last_tip_px.begin(), s.last_tip_px.end(), std::nullopt);
}

SensorReading CameraTipSensor::observe(const Measurement& truth, const PlantShape& shape, double time_s) {
  State& s = *state_;
  if (shape.centerline_mm.size() < 2)
    throw std::runtime_error(
        "the plant reports no shape; a camera needs the plant's centerline (the geometric and "
        "multibody plants report it)");
  const double period = 1.0 / settings_.frame_rate_hz;
  const double latency = settings_.latency_frames * period;
  s.remember(time_s, shape, latency + settings_.exposure_s + 3.0 * period);
  // The newest frame whose exposure ended at least `latency` ago.
  const long frame = static_cast<long>(std::floor((time_s - latency) * settings_.frame_rate_hz + 1e-9));
  if (frame == s.last_frame) {
    SensorReading held = s.last_reading;
    held.fresh = false;
    held.latency_s = time_s - static_cast<double>(frame) * period;
    if (held.valid) {
      held.measurement = truth;
      held.measurement.tip_position_mm = s.last_reading.measurement.tip_position_mm;
      held.measurement.tip_direction = s.last_reading.measurement.tip_direction;
      held.status = "held";
    }
    return held;
  }
  s.last_frame = frame;
  const double exposure_end_s = static_cast<double>(frame) * period;
  std::array<TipObservation, 2> observations;
  const std::size_t views = static_cast<std::size_t>(settings_.views);
  for (std::size_t view = 0; view < views; ++view) {
    RgbImage& image = s.frames[view];
    const int subframes = std::max(1, settings_.exposure_subframes);
    // Where the tip was, the window is drawn, noised and tracked alone; the whole frame when that fails.
    const int side = settings_.tracking_window_px;
    if (side > 0 && subframes == 1 && s.last_tip_px[view]) {
      const Eigen::Vector2d& last = *s.last_tip_px[view];
      const ImageRegion window{static_cast<int>(std::lround(last.x())) - side / 2,
                               static_cast<int>(std::lround(last.y())) - side / 2, side, side};
      s.renderView(view, s.centerlineAt(exposure_end_s), image, &window);
      s.noise.apply(image, &window);
      observations[view] = s.trackers[view].track(image, s.behind_px[view], &window);
      if (observations[view].found()) {
        s.last_tip_px[view] = observations[view].tip_px;
        continue;
      }
    }
    if (subframes == 1) {
      s.renderView(view, s.centerlineAt(exposure_end_s), image);
    } else {
      s.averager.begin(s.true_cameras[view].intrinsics.width_px, s.true_cameras[view].intrinsics.height_px);
      for (int j = 0; j < subframes; ++j) {
        const double t = exposure_end_s - settings_.exposure_s * (1.0 - double(j) / (subframes - 1));
        s.renderView(view, s.centerlineAt(t), s.sub_frame);
        s.averager.add(s.sub_frame);
      }
      s.averager.finish(image);
    }
    s.noise.apply(image);
    observations[view] = s.trackers[view].track(image, s.behind_px[view]);
    s.last_tip_px[view] =
        observations[view].found() ? std::optional<Eigen::Vector2d>(observations[view].tip_px) : std::nullopt;
  }
  SensorReading reading;
  reading.measurement = truth;
  reading.latency_s = time_s - exposure_end_s;
  const std::vector<Eigen::Vector3d>& seen = s.centerlineAt(exposure_end_s);
  if (!seen.empty()) reading.acquired_truth_mm = seen.back();
  for (std::size_t view = 0; view < views; ++view) {
    const TipObservation& o = observations[view];
    if (!o.found()) {
      reading.valid = false;
      reading.status = trackStatusName(o.status);
      s.last_reading = reading;
      return reading;
    }
  }
  const std::optional<TipEstimate> tip =
      settings_.views == 1 ? locateTipOnPlane(s.tracker_cameras[0], observations[0], settings_.plane,
                                              settings_.needle_radius_mm)
                           : triangulateTip(s.tracker_cameras[0], observations[0], s.tracker_cameras[1],
                                            observations[1], settings_.needle_radius_mm);
  if (!tip) {
    reading.valid = false;
    reading.status =
        settings_.views == 1 ? "lost: ray misses the motion plane" : "lost: views do not triangulate";
  } else {
    reading.measurement.tip_position_mm = tip->position_mm;
    reading.measurement.tip_direction = tip->direction;
    reading.status = "tracked";
  }
  s.last_reading = reading;
  return reading;
}

std::unique_ptr<CameraTipSensor> makeCameraTipSensor(const CameraSensorSettings& settings) {
  CameraSets cameras = readCameraSets(settings);
  return std::make_unique<CameraTipSensor>(settings, std::move(cameras.true_cameras),
                                           std::move(cameras.tracker_cameras));
}

bool checkCameraSensorSettings(
    CameraSensorSettings& c,
    const std::function<void(const std::string& key, const std::string& what)>& problem) {
  bool ok = true;
  const auto fail = [&](const std::string& key, const std::string& what) {
    problem(key, what);
    ok = false;
  };
  if (!(c.insertion_direction.norm() > 1e-9)) fail("sensor.insertion_direction", "must not be zero");
  if (!(c.plane.normal.norm() > 1e-9)) fail("sensor.plane_normal", "must not be zero");
  c.plane.normal.normalize();
  if (c.exposure_subframes > 1 && !(c.exposure_s > 0.0))
    fail("sensor.exposure_s", "must be above 0 with exposure_subframes > 1");
  if (auto why = trackerSettingsProblem(c.tracker)) fail("sensor.tracker", *why);
  // Each file read once, its problems under its own key; then the cameras against the rest of the settings,
  // as the run will set them up.
  const auto read = [&](const char* key, const std::string& name, std::vector<Camera>& cameras) {
    try {
      cameras = readCameraFile(name).cameras;
    } catch (const CameraFileError& e) {
      fail(key, e.what());
      return false;
    }
    if (static_cast<int>(cameras.size()) >= c.views) return true;
    fail(key, name + " has " + std::to_string(cameras.size()) + " camera(s); sensor.views = " +
                  std::to_string(c.views) + " needs " + std::to_string(c.views));
    return false;
  };
  CameraSets cameras = readCameraSets({});  // the bench's, for a file not given
  const bool true_read =
      c.true_camera_file.empty() || read("sensor.true_camera_file", c.true_camera_file, cameras.true_cameras);
  bool tracker_read = true;
  if (c.camera_file.empty())
    cameras.tracker_cameras = cameras.true_cameras;
  else
    tracker_read = read("sensor.camera_file", c.camera_file, cameras.tracker_cameras);
  if (true_read && tracker_read && ok) {
    if (auto setup = cameraSetupProblem(c, cameras.true_cameras, cameras.tracker_cameras))
      fail(c.camera_file.empty() ? "sensor.true_camera_file" : "sensor.camera_file", *setup);
  }
  return ok;
}

}  // namespace stylet
