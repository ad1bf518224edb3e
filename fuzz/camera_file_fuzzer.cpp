// libFuzzer target: any bytes as a camera file (stylet-camera/1). Reading returns cameras that project and
// write back, or throws CameraFileError naming the file; anything else is a bug.

#include "fuzz/fuzz_input_file.hpp"
#include "tracking/camera_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = stylet::fuzz::writeInputFile(data, size, "camera.yaml");
  try {
    const stylet::CameraFile cameras = stylet::readCameraFile(file.string());
    for (const auto& camera : cameras.cameras) {
      if (const auto pixel = camera.project({0.0, 1.0, 100.0})) (void)camera.rayDirection(*pixel);
    }
    (void)stylet::cameraFileText(cameras, "fuzz");
  } catch (const stylet::CameraFileError&) {
  }
  return 0;
}
