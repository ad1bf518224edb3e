// The `stylet` command: run, validate, list plugins, print the scenario key reference.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/calibrate/calibration_command.hpp"
#include "apps/camera/camera_calibrate_command.hpp"
#include "apps/camera/track_command.hpp"
#include "apps/compare/bench_comparison_command.hpp"
#include "apps/compare/compare_command.hpp"
#include "apps/emulate/emulate_command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "apps/scenario/scenario_schema.hpp"
#include "apps/stylet_version.hpp"
#include "apps/sweep/sweep_command.hpp"
#include "apps/video/video_command.hpp"
#include "plugins/plugin_loader.hpp"

namespace stylet {
namespace {

// Loads every scenario first, so that one broken file stops everything before anything runs.
bool loadAll(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
             std::vector<Scenario>& scenarios) {
  bool ok = true;
  for (const auto& file : files) {
    try {
      scenarios.push_back(loadScenario(file, overrides));
    } catch (const ScenarioError& e) {
      for (const auto& problem : e.problems()) std::cerr << "error: " << problem << "\n";
      ok = false;
    }
  }
  return ok;
}

std::string formatMm(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", v);
  return buffer;
}

// Claims every run folder before anything runs, so an unusable --out is bad input with nothing written.
bool claimFolders(const std::vector<Scenario>& scenarios, const std::string& out_dir,
                  std::vector<RunFolder>& folders) {
  const bool several = scenarios.size() > 1;
  try {
    for (const Scenario& s : scenarios)
      folders.emplace_back(several ? std::filesystem::path(out_dir) / s.name
                                   : std::filesystem::path(out_dir));
  } catch (const RunFolderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  return true;
}

int commandRun(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
               const std::string& out_dir) {
  std::vector<Scenario> scenarios;
  if (!loadAll(files, overrides, scenarios)) return kExitBadInput;
  if (auto problem = duplicateNameProblem(scenarios)) {
    std::cerr << "error: " << *problem << "\n";
    return kExitBadInput;
  }
  for (const auto& s : scenarios) {
    if (s.mode == "calibration") {
      std::cerr << "error: " << s.source_file << ": mode is calibration: run it with `stylet calibrate`\n";
      return kExitBadInput;
    }
  }
  std::vector<LoadedPlugins> plugins;
  for (const auto& s : scenarios) {
    try {
      plugins.push_back(loadScenarioPlugins(s));
    } catch (const std::exception& e) {
      std::cerr << "error: " << s.source_file << ": " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  std::vector<RunFolder> folders;
  if (!claimFolders(scenarios, out_dir, folders)) return kExitBadInput;
  int exit_code = kExitOk;
  int name_width = 28;  // wide enough for the longest name, so the columns line up
  for (const auto& s : scenarios) name_width = std::max(name_width, static_cast<int>(s.name.size()));
  std::printf("%-*s %12s %10s %12s %10s %10s %9s  %s\n", name_width, "scenario", "final_err_mm", "paper",
              "max_err_mm", "paper", "solve_us", "tension_N", "status");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    if (interruptionRequested()) break;
    RunReport r;
    try {
      r = runScenario(s, plugins[i], folders[i], true);
    } catch (const std::exception& e) {
      std::cerr << "error: " << s.name << ": " << e.what() << "\n";
      return interruptionRequested() ? interruptionExitCode() : kExitRunStopped;
    }
    const auto& st = r.statistics;
    // Open-loop runs have no reference, so no error to show.
    std::printf("%-*s %12s %10s %12s %10s %10.1f %9.3f  %s\n", name_width, s.name.c_str(),
                s.openLoop() ? "-" : formatMm(st.final_error_mm).c_str(),
                s.paper_final_error_mm ? formatMm(*s.paper_final_error_mm).c_str() : "-",
                s.openLoop() ? "-" : formatMm(st.max_error_mm).c_str(),
                s.paper_max_error_mm ? formatMm(*s.paper_max_error_mm).c_str() : "-", r.median_solve_us,
                st.max_tension_N,
                r.state == "finished"  ? "ok"
                : r.state == "stopped" ? "STOPPED"
                : r.state == "failed"  ? "FAILED"
                                       : "INTERRUPTED");
    std::fflush(stdout);
    if (r.state == "stopped" || r.state == "interrupted") {
      std::cerr << (r.state == "stopped" ? "stopped safely: " : "interrupted: ") << s.name << ": " << r.reason
                << " (" << r.outcome.safeStateText() << ")\n";
    } else if (r.state == "failed") {
      std::cerr << "failed: " << s.name << ": " << r.reason << "\n";
    }
    if (r.state != "finished" && exit_code == kExitOk) exit_code = kExitRunStopped;
    if (!r.plot_problem.empty())
      std::cerr << "warning: " << s.name << ": no plots: " << r.plot_problem << "\n";
    if (!r.video_problem.empty())
      std::cerr << "warning: " << s.name << ": no video: " << r.video_problem << "\n";
  }
  std::cerr << "results in " << out_dir << "\n";
  return interruptionRequested() ? interruptionExitCode() : exit_code;
}

int commandValidate(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  std::vector<Scenario> scenarios;
  if (!loadAll(files, overrides, scenarios)) return kExitBadInput;
  if (auto problem = duplicateNameProblem(scenarios)) {
    std::cerr << "error: " << *problem << "\n";
    return kExitBadInput;
  }
  for (const auto& s : scenarios) {
    try {
      // The plugins may reject their configuration too; calibration scenarios use only the plant.
      if (s.mode == "calibration") {
        loadScenarioPlant(s);
      } else {
        loadScenarioPlugins(s);
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << s.source_file << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    std::cout << s.source_file << ": ok (" << s.name << ", " << s.steps << " steps)\n";
  }
  return 0;
}

std::string capabilityText(uint32_t c) {
  std::string text;
  const auto add = [&](uint32_t bit, const char* name) {
    if (c & bit) text += std::string(text.empty() ? "" : ", ") + name;
  };
  add(STYLET_DRIVER_SIMULATED, "simulated");
  add(STYLET_DRIVER_HARDWARE, "hardware");
  add(STYLET_DRIVER_CAN_RESET, "resets itself");
  add(STYLET_DRIVER_NEEDS_HOMING, "needs homing by a person");
  return text.empty() ? "none declared" : text;
}

int commandPlugins() {
  std::cout << "search path:";
  for (const auto& dir : pluginSearchDirectories()) std::cout << " " << dir.string();
  std::cout << "\n";
  for (const auto& p : discoverPlugins()) {
    if (!p.usable) {
      std::cout << "refused  " << p.info.file.string() << "\n    " << p.refusal << "\n";
      continue;
    }
    const PluginInfo& info = p.info;
    const bool driver = info.kind == PluginKind::driver;
    std::cout << pluginKindName(info.kind) << "  " << info.name << " " << info.version << "  "
              << info.file.string() << "\n    " << info.description << "\n";
    if (driver) std::cout << "    capabilities: " << capabilityText(info.capabilities) << "\n";
    std::cout << "    keys (" << (driver ? "plant." : "controller.") << "*):\n";
    for (const KeySpec& k : keySpecsOf(info.keys, driver ? "plant" : "controller")) {
      std::cout << "      " << k.path << ": " << describeExpected(k) << ", default "
                << (k.required               ? "required"
                    : k.default_yaml.empty() ? "none"
                                             : k.default_yaml)
                << "\n        " << k.doc << "\n";
    }
  }
  return 0;
}

}  // namespace
}  // namespace stylet

int main(int argc, char** argv) {
  CLI::App app{"stylet: simulation testbed and bilinear MPC for the OncoReach steerable stylet"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print the version and the git commit, then exit");

  std::vector<std::string> run_files, overrides;
  std::string out_dir = "results";
  auto* run = app.add_subcommand("run", "Run scenarios headless; one run folder each");
  run->add_option("scenarios", run_files, "Scenario YAML files")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "Output folder (several scenarios: one subfolder each)")
      ->capture_default_str();
  run->add_option("--set", overrides, "Override a scenario key: key.path=value (YAML value)");

  std::vector<std::string> validate_files;
  auto* validate = app.add_subcommand("validate", "Check scenarios and their plugins without running");
  validate->add_option("scenarios", validate_files, "Scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("--set", overrides, "Override a scenario key: key.path=value");

  stylet::CalibrateOptions calibrate_options;
  calibrate_options.out_dir = "results/calibration";
  auto* calibrate = app.add_subcommand(
      "calibrate", "Fit kappa = c tau per tendon from planar insertions (paper Sec. II-C)");
  calibrate->add_option("scenario", calibrate_options.scenario_file, "Scenario with mode: calibration")
      ->required()
      ->check(CLI::ExistingFile);
  calibrate
      ->add_option("--trajectories", calibrate_options.trajectories_csv,
                   "Measured paths instead of the plant: CSV tendon,tension_N,x_mm,y_mm,z_mm (tendon 1-3)")
      ->check(CLI::ExistingFile);
  calibrate->add_option("--out", calibrate_options.out_dir, "Output folder")->capture_default_str();
  calibrate->add_option("--set", calibrate_options.overrides, "Override a scenario key: key.path=value");

  stylet::CompareOptions compare_options;
  compare_options.out_dir = "results/compare";
  auto* compare =
      app.add_subcommand("compare", "Geometric model vs the plant on open-loop profiles (paper Sec. V-B)");
  compare->add_option("scenarios", compare_options.scenario_files, "Scenarios with mode: open_loop")
      ->required()
      ->check(CLI::ExistingFile);
  compare->add_option("--out", compare_options.out_dir, "Output folder (several: one subfolder each)")
      ->capture_default_str();
  compare->add_option("--set", compare_options.overrides, "Override a scenario key: key.path=value");

  stylet::SweepOptions sweep_options;
  sweep_options.out_dir = "results/sweep";
  auto* sweep = app.add_subcommand("sweep", "Run one scenario over every combination of key values");
  sweep->add_option("scenario", sweep_options.scenario_file, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--vary", sweep_options.variations,
                    "A key and its values as a YAML list: key.path=[v1, v2, ...] (repeat for a grid)");
  sweep->add_option("--set", sweep_options.overrides, "Override a scenario key in every run: key.path=value");
  sweep->add_option("--out", sweep_options.out_dir, "Output folder")->capture_default_str();
  sweep->add_flag("--force", sweep_options.force, "Run a sweep of more than 10000 combinations");

  stylet::CameraCalibrateOptions camera_options;
  auto* camera_calibrate = app.add_subcommand(
      "camera-calibrate", "Calibrate the bench cameras from checkerboard views (rendered, or image files)");
  camera_calibrate->add_option("--out", camera_options.out_file, "Camera file to write")
      ->capture_default_str();
  camera_calibrate
      ->add_option("--true-cameras", camera_options.true_camera_file,
                   "Camera file of the cameras to render (default: the bench's top and side cameras)")
      ->check(CLI::ExistingFile);
  camera_calibrate->add_option("--cameras", camera_options.cameras, "How many of them to calibrate")
      ->capture_default_str();
  camera_calibrate->add_option("--board-views", camera_options.board_views, "Board views per camera")
      ->capture_default_str();
  camera_calibrate->add_option("--board", camera_options.board, "Inner corners, COLUMNSxROWS (sum odd)")
      ->capture_default_str();
  camera_calibrate->add_option("--square-mm", camera_options.square_mm, "Board square size (mm)")
      ->capture_default_str();
  camera_calibrate
      ->add_option("--noise", camera_options.pixel_noise_std, "Pixel noise of the renders (8-bit levels)")
      ->capture_default_str();
  camera_calibrate->add_option("--seed", camera_options.seed, "Seed of the board poses and the noise")
      ->capture_default_str();
  camera_calibrate->add_option("--images", camera_options.images_dir,
                               "A real camera: folder of checkerboard images instead of renders");
  camera_calibrate->add_option("--reference", camera_options.reference_image,
                               "With --images: an image of the board at its known place in the world");
  camera_calibrate->add_option("--reference-corner-mm", camera_options.reference_corner_mm,
                               "With --images: world position of the board's first inner corner, x,y,z");
  camera_calibrate->add_option("--reference-u", camera_options.reference_u_axis,
                               "With --images: world direction of the board's columns, x,y,z");
  camera_calibrate->add_option("--reference-v", camera_options.reference_v_axis,
                               "With --images: world direction of the board's rows, x,y,z");
  camera_calibrate->add_option("--name", camera_options.camera_name, "With --images: the camera's name")
      ->capture_default_str();

  stylet::VideoOptions video_options;
  auto* video =
      app.add_subcommand("video", "Make an MP4 of a finished run (scenarios with outputs.video: true)");
  video->add_option("run_dir", video_options.run_dir, "Run folder")->required();
  video->add_option("--out", video_options.out_file, "Video file (default RUN_DIR/video.mp4)");
  video->add_option("--camera", video_options.camera_file, "Camera file to film with (default: the bench's)")
      ->check(CLI::ExistingFile);
  video->add_option("--view", video_options.view, "Which camera of it (1 = top, 2 = side)")
      ->capture_default_str();
  video->add_option("--fps", video_options.frames_per_second, "Frame rate (default: real time)");
  video->add_option("--png", video_options.png_dir, "Also write every frame as PNG into this folder");

  stylet::TrackOptions track_options;
  std::vector<double> plane_point{0, 0, 0}, plane_normal{1, 0, 0}, entry_point{0, 0, 0}, insertion{0, 0, 1},
      weights{-1.0 / 3, -1.0 / 3, -1.0 / 3};
  auto* track = app.add_subcommand(
      "track", "Track the needle's tip in an image folder, a video file or a V4L2 device; CSV of the tip");
  track->add_option("input", track_options.input, "Image folder, video file, or device (/dev/video0 or 0)")
      ->required();
  track->add_option("--camera", track_options.camera_file, "Camera file (stylet camera-calibrate)")
      ->required();
  track->add_option("--view", track_options.view, "Which camera of the file")->capture_default_str();
  track->add_option("--out", track_options.out_file, "CSV to write")->capture_default_str();
  track->add_option("--fps", track_options.folder_frames_per_second, "Frame rate of an image folder")
      ->capture_default_str();
  track->add_option("--max-frames", track_options.max_frames, "Stop after this many frames (0: all)")
      ->capture_default_str();
  track->add_option("--plane-point", plane_point, "A point of the motion plane, mm")->expected(3);
  track->add_option("--plane-normal", plane_normal, "The motion plane's normal")->expected(3);
  track->add_option("--entry-point", entry_point, "Where the needle enters the phantom, mm")->expected(3);
  track->add_option("--insertion-direction", insertion, "The direction of insertion")->expected(3);
  track->add_option("--needle-radius", track_options.sensor.needle_radius_mm, "Needle radius as seen, mm")
      ->capture_default_str();
  track->add_option("--weights", weights, "RGB decomposition weights of the score")->expected(3);
  track->add_option("--offset", track_options.sensor.tracker.channel_offset, "Offset of the score")
      ->capture_default_str();
  track->add_option("--threshold", track_options.sensor.tracker.threshold, "Needle pixels score above it")
      ->capture_default_str();
  track->add_option("--min-area", track_options.sensor.tracker.min_area_px, "Smallest needle component, px")
      ->capture_default_str();

  stylet::EmulateOptions emulate_options;
  auto* emulate = app.add_subcommand(
      "emulate",
      "Emulate the bench's microcontroller on a pseudo-terminal or a loopback TCP port (docs/bench.md)");
  emulate->add_option("scenario", emulate_options.scenario_file, "Bench scenario (its emulator section)")
      ->required()
      ->check(CLI::ExistingFile);
  emulate->add_flag("--pty", emulate_options.pty, "Serve on a new pseudo-terminal; prints its path");
  emulate->add_option("--tcp", emulate_options.tcp_port, "Serve on 127.0.0.1:PORT (0: a free port)")
      ->check(CLI::Range(0, 65535));
  emulate->add_option("--fault", emulate_options.faults,
                      "Inject a fault: KIND@TIME[+DURATION][:VALUE] (repeat)");
  emulate->add_option("--log", emulate_options.log_file, "Write the device's state (CSV) as it goes");
  emulate->add_option("--duration", emulate_options.duration_s, "Stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  emulate
      ->add_option("--sessions", emulate_options.sessions,
                   "TCP: stop after this many host sessions (0: never)")
      ->check(CLI::NonNegativeNumber);
  emulate->add_option("--set", emulate_options.overrides, "Override a scenario key: key.path=value");
  stylet::BenchComparisonOptions bench_compare_options;
  auto* bench_compare = app.add_subcommand(
      "bench-compare", "Bench runs (through the emulator) against the same scenarios simulated directly");
  bench_compare
      ->add_option("runs", bench_compare_options.run_folders, "Run folders in pairs: BENCH_RUN SIM_RUN ...")
      ->required()
      ->check(CLI::ExistingDirectory);
  bench_compare
      ->add_option("--max-difference-mm", bench_compare_options.max_difference_mm,
                   "Exit 1 when a true final tip is further than this from the simulated one")
      ->check(CLI::NonNegativeNumber);
  app.add_subcommand("plugins", "List the plugins found, and why any were refused");
  app.add_subcommand("schema", "Print every scenario key with type, unit and default (Markdown)");

  stylet::installInterruptionHandlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a success; any misuse is bad input (exit 2), not one of CLI11's own codes.
    const int code = app.exit(e);
    return code == 0 ? 0 : stylet::kExitBadInput;
  }
  if (app.get_subcommands().empty() && !show_version) {
    std::cerr << app.help();
    return stylet::kExitBadInput;
  }
  int code = stylet::kExitOk;
  if (show_version) {
    std::cout << "stylet " << stylet::kStyletVersion << " (commit " << stylet::kStyletGitCommit
              << ", plugin ABI " << STYLET_PLUGIN_ABI_VERSION << ")\n";
  } else if (*run) {
    code = stylet::commandRun(run_files, overrides, out_dir);
  } else if (*validate) {
    code = stylet::commandValidate(validate_files, overrides);
  } else if (*calibrate) {
    code = stylet::runCalibrateCommand(calibrate_options);
  } else if (*compare) {
    code = stylet::runCompareCommand(compare_options);
  } else if (*sweep) {
    code = stylet::runSweepCommand(sweep_options);
  } else if (*camera_calibrate) {
    code = stylet::runCameraCalibrateCommand(camera_options);
  } else if (*track) {
    const auto vector3 = [](const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
    track_options.sensor.plane.point_mm = vector3(plane_point);
    track_options.sensor.plane.normal = vector3(plane_normal);
    track_options.sensor.entry_point_mm = vector3(entry_point);
    track_options.sensor.insertion_direction = vector3(insertion);
    track_options.sensor.tracker.channel_weights = {weights[0], weights[1], weights[2]};
    code = stylet::runTrackCommand(track_options);
  } else if (*bench_compare) {
    code = stylet::runBenchComparisonCommand(bench_compare_options);
  } else if (*emulate) {
    code = stylet::runEmulateCommand(emulate_options);
  } else if (*video) {
    code = stylet::runVideoCommand(video_options);
  } else if (app.got_subcommand("plugins")) {
    code = stylet::commandPlugins();
  } else if (app.got_subcommand("schema")) {
    std::cout << stylet::schemaMarkdown(stylet::documentedScenarioKeys());
  }
  // What the command printed is a result too (a table, a schema): a failed write is not success.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "error: cannot write to standard output\n";
    if (code == stylet::kExitOk) code = stylet::kExitRunStopped;
  }
  return code;
}
