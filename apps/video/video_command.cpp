#include "apps/video/video_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/camera/image_io.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/command_input_error.hpp"
#include "apps/run/organ_surfaces_file.hpp"
#include "apps/video/run_log.hpp"
#include "common/organ_colours.hpp"
#include "render/bench_cameras.hpp"
#include "render/bench_scene.hpp"
#include "render/osmesa_renderer.hpp"
#include "render/shape_frames.hpp"
#include "render/video_encoder.hpp"
#include "render/video_overlay.hpp"
#include "tracking/camera_file.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

Camera videoCamera(const VideoOptions& o) {
  const std::vector<Camera> cameras = o.camera_file.empty()
                                          ? std::vector<Camera>{benchTopCamera(), benchSideCamera()}
                                          : readCameraFile(o.camera_file).cameras;
  if (o.view < 1 || o.view > static_cast<int>(cameras.size()))
    throw CommandInputError("--view " + std::to_string(o.view) + ": there are " +
                            std::to_string(cameras.size()) + " camera(s)");
  return cameras[static_cast<std::size_t>(o.view - 1)];
}

double realTimeRate(const std::vector<LoggedStep>& log) {
  if (log.size() < 2) return 20.0;
  std::vector<double> steps;
  for (std::size_t i = 1; i < log.size(); ++i) steps.push_back(log[i].time_s - log[i - 1].time_s);
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double dt = steps[steps.size() / 2];
  return dt > 1e-6 ? std::clamp(1.0 / dt, 1.0, 240.0) : 20.0;
}

// The reference path as the renderer draws it: a thin tube through the logged reference points (none for a
// fixed target) and the current reference as a sphere.
void addReference(Scene& scene, const std::vector<LoggedStep>& log, std::size_t index) {
  SceneTube path;
  path.radius_mm = 0.25;
  path.colour = {0.3f, 0.6f, 0.95f, 1.0f};
  path.capped = false;
  for (const auto& s : log)
    if (path.points_mm.empty() || (s.reference_mm - path.points_mm.back()).norm() > 0.5)
      path.points_mm.push_back(s.reference_mm);
  if (path.points_mm.size() > 1) scene.tubes.push_back(std::move(path));
  scene.spheres.push_back({log[index].reference_mm, 1.5, {0.95f, 0.55f, 0.1f, 1.0f}});
}

// The organs at risk the run wrote (organs.csv), translucent in their colours, each named at its centre.
void drawOrgans(const std::vector<OrganDrawing>& organs, std::vector<SceneSurface>& surfaces,
                std::vector<VideoLabel>& labels) {
  for (std::size_t i = 0; i < organs.size(); ++i) {
    const Rgb8 rgb = organColour(i);
    surfaces.push_back({organs[i].corners_mm, {rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 0.35f}});
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : organs[i].corners_mm) center += p;
    if (!organs[i].corners_mm.empty()) center /= static_cast<double>(organs[i].corners_mm.size());
    labels.push_back({organs[i].name, center, rgb});
  }
}

}  // namespace

void makeRunVideo(const VideoOptions& o) {
  const fs::path dir(o.run_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw CommandInputError(o.run_dir + ": not a run folder");
  if (!fs::exists(dir / "log.csv", ec))
    throw CommandInputError(o.run_dir + " has no log.csv: not a run folder (make one with `stylet run`)");
  if (!fs::exists(dir / "shapes.csv", ec))
    throw CommandInputError(
        o.run_dir +
        " has no shapes.csv: the run did not record its shape every step; re-run the "
        "scenario with outputs.video: true (stylet run SCENARIO --set outputs.video=true)");
  if (!(o.frames_per_second >= 0.0 && o.frames_per_second <= 240.0))
    throw CommandInputError("--fps: expected 0..240");
  const std::vector<LoggedStep> log = readRunLog(dir / "log.csv");
  const std::vector<ShapeFrame> shapes = readShapeFrames(dir / "shapes.csv");
  if (shapes.empty()) throw CommandInputError((dir / "shapes.csv").string() + ": no shapes recorded");
  const std::vector<OrganDrawing> organs = fs::exists(dir / "organs.csv", ec)
                                               ? readOrganSurfaces(dir / "organs.csv")
                                               : std::vector<OrganDrawing>{};
  const Camera camera = videoCamera(o);
  const fs::path out = o.out_file.empty() ? dir / "video.mp4" : fs::path(o.out_file);
  if (out.extension() != ".mp4") throw CommandInputError("--out: the video file must end in .mp4");
  if (!o.png_dir.empty()) fs::create_directories(o.png_dir);

  RenderSettings quality;
  quality.multisamples = 4;  // a video is made once; edges without stair steps are worth the time
  OsMesaRenderer renderer(camera, quality);
  const double rate = o.frames_per_second > 0.0 ? o.frames_per_second : realTimeRate(log);
  VideoEncoder encoder(out, camera.intrinsics.width_px, camera.intrinsics.height_px + kPlotStripHeightPx,
                       {rate, 20});
  Scene scene;
  std::vector<SceneSurface> organ_surfaces;
  std::vector<VideoLabel> labels;
  drawOrgans(organs, organ_surfaces, labels);
  RgbImage render, frame;
  std::size_t shape_index = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    // The latest shape at or before this step (shapes are recorded every step; a missing one holds the last).
    while (shape_index + 1 < shapes.size() && shapes[shape_index + 1].step <= log[i].step) ++shape_index;
    scene.clear();
    addBenchFixtures(scene);
    addDetailedStylet(scene, shapes[shape_index].shape);
    addReference(scene, log, i);
    scene.surfaces = organ_surfaces;
    renderer.render(scene, render);
    composeVideoFrame(render, camera, log, i, labels, frame);
    encoder.addFrame(frame);
    if (!o.png_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", i);
      writePngFile(fs::path(o.png_dir) / name, frame);
    }
    if (o.progress && (i % 20 == 0 || i + 1 == log.size()))
      std::fprintf(stderr, "\rvideo: frame %zu/%zu", i + 1, log.size());
  }
  if (o.progress) std::fprintf(stderr, "\n");
  encoder.finish();
}

int runVideoCommand(const VideoOptions& options) {
  try {
    makeRunVideo(options);
    const fs::path out =
        options.out_file.empty() ? fs::path(options.run_dir) / "video.mp4" : fs::path(options.out_file);
    std::printf("video: %s\n", out.string().c_str());
    return kExitOk;
  } catch (const VideoError& e) {  // encoding or writing the video
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  } catch (const ImageFileError& e) {  // writing a PNG frame
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  } catch (const std::exception& e) {  // a run folder without what the video needs, bad options
    std::cerr << "error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace stylet
