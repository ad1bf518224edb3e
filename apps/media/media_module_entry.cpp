// The entry of stylet-media.so: its table of the camera, video and tracking functions, handed to a host of
// the same build only.
#include "apps/media/media_host.hpp"
#include "apps/media/media_module.hpp"

namespace {

std::unique_ptr<stylet::TipSensor> makeCameraSensor(const stylet::CameraSensorSettings& settings) {
  return stylet::makeCameraTipSensor(settings);
}

const stylet::MediaModule kModule = {
    stylet::checkCameraSensorSettings, makeCameraSensor,        stylet::makeRunVideo,
    stylet::runVideoCommand,           stylet::runTrackCommand, stylet::runCameraCalibrateCommand};

}  // namespace

extern "C" __attribute__((visibility("default"))) const stylet::MediaModule* stylet_media_module(
    const char* host_fingerprint, const stylet::MediaHostServices* host) {
  if (!host_fingerprint || !host || stylet::mediaModuleFingerprint() != host_fingerprint) return nullptr;
  stylet::setMediaHostServices(*host);
  return &kModule;
}
