// Compiled into the host's loader and into stylet-media.so alike: each side's view of the table.
#include "apps/media/media_module.hpp"

namespace stylet {

std::string mediaModuleFingerprint() {
  return std::string("stylet-media/1 ") + STYLET_PROJECT_VERSION + " " + std::to_string(sizeof(MediaModule)) +
         ":" + std::to_string(sizeof(MediaHostServices)) + ":" +
         std::to_string(sizeof(CameraSensorSettings)) + ":" + std::to_string(sizeof(VideoOptions)) + ":" +
         std::to_string(sizeof(TrackOptions)) + ":" + std::to_string(sizeof(CameraCalibrateOptions));
}

}  // namespace stylet
