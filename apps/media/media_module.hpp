#pragma once
/// @file
/// The camera, video and tracking code (OpenCV, FFmpeg, OSMesa) lives in a module of its own,
/// stylet-media.so, loaded the first time a command needs it: the ~240 shared libraries those bring cost
/// every start of `stylet` ~0.3 s of symbol lookups, which a run without a camera does not need (a study
/// starts one process per run). The module is part of the host, built and installed with it, not a plugin:
/// its table is C++ and it must come from the same build (mediaModuleFingerprint()).

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/camera/camera_calibrate_command.hpp"
#include "apps/camera/track_command.hpp"
#include "apps/video/video_command.hpp"
#include "sensing/camera_tip_sensor.hpp"

namespace stylet {

/// The module cannot be found, loaded or is from another build: what() names the file(s) and the reason.
class MediaModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the module does, each the function of the same name in its own header.
struct MediaModule {
  bool (*check_camera_sensor_settings)(
      CameraSensorSettings& settings,
      const std::function<void(const std::string& key, const std::string& what)>& problem);
  std::unique_ptr<TipSensor> (*make_camera_tip_sensor)(const CameraSensorSettings& settings);
  void (*make_run_video)(const VideoOptions& options);
  int (*run_video_command)(const VideoOptions& options);
  int (*run_track_command)(const TrackOptions& options);
  int (*run_camera_calibrate_command)(const CameraCalibrateOptions& options);
};

/// What the module asks of the host: the one process-wide state it shares (signals,
/// apps/io/interruption.hpp), which a copy inside the module would not see.
struct MediaHostServices {
  void (*make_interruption_immediate)();
  bool (*interruption_requested)();
  int (*interruption_exit_code)();
  const char* (*interruption_text)();
};

/// The module's file name, and the function it exports: given the host's fingerprint and services, its table
/// (nullptr when the fingerprints differ).
constexpr const char* kMediaModuleFileName = "stylet-media.so";
constexpr const char* kMediaModuleEntryName = "stylet_media_module";
using MediaModuleEntry = const MediaModule* (*)(const char* host_fingerprint, const MediaHostServices* host);

/// The version and the layout of every type the table passes: a module from another build differs.
/// (media_fingerprint.cpp, compiled into both the host and the module.)
std::string mediaModuleFingerprint();

/// Loads the module on first use (where apps/io/host_module.hpp looks) and keeps it for the life of the
/// process. Throws MediaModuleError.
const MediaModule& mediaModule();

/// A subcommand made of the module: its exit code, or 1 with the reason on stderr when the module is missing.
int runMediaCommand(const std::function<int(const MediaModule&)>& command);

}  // namespace stylet
