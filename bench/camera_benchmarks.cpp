// Cost of the synthetic camera: rendering the multibody plant's default scene at 640x480 (the camera's view:
// the needle in the phantom; the video's: every link, disk and tendon), in one and two views; tracking one
// frame; encoding one frame of video; and one step of the camera sensor (render, noise, track, locate).
// Run: build/bin/stylet_camera_benchmarks (Release build).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "render/bench_cameras.hpp"
#include "render/bench_scene.hpp"
#include "render/frame_effects.hpp"
#include "render/osmesa_renderer.hpp"
#include "render/video_encoder.hpp"
#include "sensing/camera_tip_sensor.hpp"
#include "simulation/multibody/multibody_plant.hpp"

namespace stylet {
namespace {

// The multibody plant's shape 100 mm into the default insertion with 3 N on tendon 1.
const PlantShape& defaultShape() {
  static const PlantShape shape = [] {
    MultibodyPlant plant(MultibodyPlantSettings{});
    Command command;
    command.virtual_input(0) = 20.0;
    command.tendon_tensions_N << 3.0, 0.0, 0.0;
    for (int step = 0; step < 100; ++step) {
      plant.writeCommand(command);
      plant.advance(0.05);
    }
    PlantShape s;
    plant.readShape(s);
    return s;
  }();
  return shape;
}

Scene sceneFor(bool detailed) {
  Scene scene;
  addBenchFixtures(scene);
  if (detailed)
    addDetailedStylet(scene, defaultShape());
  else
    addCameraNeedle(scene, defaultShape().centerline_mm, defaultShape().centerline_radius_mm);
  return scene;
}

void renderDefaultScene(benchmark::State& state) {
  const bool detailed = state.range(0) != 0;
  const int views = static_cast<int>(state.range(1));
  const Scene scene = sceneFor(detailed);
  OsMesaRenderer top(benchTopCamera()), side(benchSideCamera());
  RgbImage a, b;
  for (auto _ : state) {
    top.render(scene, a);
    if (views == 2) side.render(scene, b);
    benchmark::DoNotOptimize(a.pixels.data());
  }
  state.SetLabel(std::string(detailed ? "video scene" : "camera scene") + ", " + std::to_string(views) +
                 " view(s)");
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * views), benchmark::Counter::kIsRate);
}
BENCHMARK(renderDefaultScene)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void trackOneFrame(benchmark::State& state) {
  OsMesaRenderer renderer(benchTopCamera());
  RgbImage frame;
  renderer.render(sceneFor(false), frame);
  PixelNoise(2.0, 1).apply(frame);
  TipTracker tracker;
  const Eigen::Vector2d behind(-5000.0, 240.0);
  for (auto _ : state) benchmark::DoNotOptimize(tracker.track(frame, behind));
}
BENCHMARK(trackOneFrame)->Unit(benchmark::kMicrosecond)->UseRealTime();

void encodeOneFrame(benchmark::State& state) {
  OsMesaRenderer renderer(benchTopCamera());
  RgbImage frame;
  renderer.render(sceneFor(true), frame);
  const auto file = std::filesystem::temp_directory_path() / "stylet_bench_encode.mp4";
  {
    VideoEncoder encoder(file, frame.width, frame.height);
    for (auto _ : state) {
      frame.pixels[static_cast<std::size_t>(state.iterations() % 1000)] ^= 1;  // not the same frame twice
      encoder.addFrame(frame);
    }
    encoder.finish();
  }
  std::filesystem::remove(file);
}
BENCHMARK(encodeOneFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// A camera sensor's step with a new frame every call (render, noise, track, locate) for 1 or 2 views, whole
// frames (window 0) or the 128 px tracking window around the last tip (the default).
void cameraSensorStep(benchmark::State& state) {
  CameraSensorSettings settings;
  settings.views = static_cast<int>(state.range(0));
  settings.tracking_window_px = static_cast<int>(state.range(1));
  settings.frame_rate_hz = 1000.0;  // a new frame every call
  settings.latency_frames = 0;
  const std::unique_ptr<CameraTipSensor> sensor = makeCameraTipSensor(settings);
  sensor->reset();
  Measurement truth;
  double time_s = 0.0;
  for (auto _ : state) {
    time_s += 0.05;
    benchmark::DoNotOptimize(sensor->observe(truth, defaultShape(), time_s));
  }
  state.SetLabel(std::to_string(settings.views) + " view(s), " +
                 (settings.tracking_window_px > 0 ? "128 px window" : "whole frames"));
}
BENCHMARK(cameraSensorStep)
    ->ArgsProduct({{1, 2}, {0, 128}})
    ->ArgNames({"views", "window"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace stylet

BENCHMARK_MAIN();
