#include "render/bench_cameras.hpp"

#include <numbers>

namespace stylet {
namespace {

Camera benchCamera(const char* name, const Eigen::Vector3d& eye, const Eigen::Vector3d& up) {
  Camera camera;
  camera.name = name;
  camera.intrinsics = CameraIntrinsics::fromHorizontalFov(640, 480, std::numbers::pi / 3.0);
  camera.intrinsics.distortion = {-0.06, 0.012, 0.0, 0.0, 0.0};
  camera.pose = CameraPose::lookAt(eye, {0.0, 0.0, 105.0}, up);
  return camera;
}

}  // namespace

Camera benchTopCamera() { return benchCamera("top", {kBenchCameraDistanceMm, 0.0, 105.0}, {0.0, -1.0, 0.0}); }

Camera benchSideCamera() {
  return benchCamera("side", {0.0, -kBenchCameraDistanceMm, 105.0}, {-1.0, 0.0, 0.0});
}

}  // namespace stylet
