#pragma once
/// @file
/// `stylet camera-calibrate`: calibrates the bench cameras as on the bench. From renders of the true cameras
/// (the synthetic bench; recovered against true parameters are printed) or from image files of one real
/// camera (checkerboard views plus one view of the reference board at a known place). Writes a camera file
/// (stylet-camera/1) that `sensor.camera_file` and `stylet track` load.

#include <cstdint>
#include <string>

namespace stylet {

struct CameraCalibrateOptions {
  std::string out_file = "results/camera/calibrated_cameras.yaml";
  std::string true_camera_file;  ///< empty: the bench's cameras
  int cameras = 2;               ///< how many of them to calibrate
  int board_views = 15;
  std::string board = "9x6";  ///< inner corners across x down
  double square_mm = 15.0;
  double pixel_noise_std = 2.0;
  std::uint64_t seed = 1;
  // From images instead of renders (one camera):
  std::string images_dir, reference_image;
  std::string reference_corner_mm, reference_u_axis, reference_v_axis;  ///< "x,y,z"
  std::string camera_name = "top";
  double max_megapixels = 25.0;  ///< pixel budget of each image file, checked in its header before decoding
};

/// Returns the exit code: 0 written, 2 bad input or a calibration that cannot be made.
int runCameraCalibrateCommand(const CameraCalibrateOptions& options);

}  // namespace stylet
