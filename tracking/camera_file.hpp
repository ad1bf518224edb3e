#pragma once
/// @file
/// Camera files (format stylet-camera/1): one or more cameras, each with its image size, intrinsics (focal
/// lengths and principal point, or a horizontal field of view), OpenCV's distortion coefficients and its pose
/// (world-to-camera rotation and translation, or an eye, a target and an up direction). `stylet
/// camera-calibrate` writes them; the camera sensor and `stylet track` read them. Read strictly: every
/// problem names the file, line, column and key.

#include <stdexcept>
#include <string>
#include <vector>

#include "render/camera_model.hpp"

namespace stylet {

class CameraFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraCalibrationInfo {
  double rms_reprojection_px = -1.0;  ///< < 0: not calibrated (a true camera)
  int views = 0;
};

struct CameraFile {
  std::vector<Camera> cameras;
  std::vector<CameraCalibrationInfo> calibration;  ///< one per camera
};

CameraFile readCameraFile(const std::string& file);
/// Text of a camera file, every number to full precision; `comment` goes in a header line.
std::string cameraFileText(const CameraFile& cameras, const std::string& comment);

}  // namespace stylet
