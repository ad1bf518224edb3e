#pragma once
/// @file
/// The bench's camera calibration end to end: views of a checkerboard -> intrinsics and distortion, a view of
/// the reference board at its known place -> the camera's pose in the world. From images (a real camera) or
/// from renders of a true camera (the synthetic one), which then also says how far the result is from the
/// truth.

#include <cstdint>
#include <string>
#include <vector>

#include "render/camera_model.hpp"
#include "render/rgb_image.hpp"
#include "tracking/camera_calibration.hpp"

namespace stylet {

struct CameraCalibrationResult {
  Camera camera;
  IntrinsicCalibration intrinsic;
  double pose_rms_reprojection_px = 0.0;
  int views_offered = 0;  ///< the board was found in intrinsic.views of them
};

/// Throws std::invalid_argument naming what failed (too few boards found, no reference board).
CameraCalibrationResult calibrateFromImages(const std::string& name, const std::vector<RgbImage>& views,
                                            const RgbImage& reference_view, const BoardPlacement& reference,
                                            const CheckerboardSpec& board);

struct RenderedCalibrationSettings {
  CheckerboardSpec board;
  int views = 15;
  double pixel_noise_std = 2.0;  ///< 8-bit levels
  std::uint64_t seed = 1;
};

/// Renders the board through `truth` (views from calibrationPlacements, the reference from
/// referencePlacement) and calibrates from the frames.
CameraCalibrationResult calibrateFromRenders(const Camera& truth,
                                             const RenderedCalibrationSettings& settings);

}  // namespace stylet
