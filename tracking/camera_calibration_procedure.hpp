#pragma once
/// @file
/// The bench's camera calibration end to end: views of a checkerboard -> intrinsics and distortion, a view of
/// the reference board at its known place -> the camera's pose in the world. From images (a real camera) or
/// from renders of a true camera (the synthetic one), which then also says how far the result is from the
/// truth.

#include <cstdint>
#include <functional>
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

/// The calibration view with this index (0 .. count-1), made or read when asked: the board is searched in
/// one view at a time and the view dropped, so memory holds one image however many views there are (and a
/// source may stop the procedure between views by throwing).
using CalibrationViewSource = std::function<RgbImage(int index)>;

/// Searches views 0 .. view_count-1, then asks for the view of the reference board. Throws
/// std::invalid_argument naming what failed (views of different sizes, too few boards found, no reference
/// board); what the sources throw passes through.
CameraCalibrationResult calibrateFromImages(const std::string& name, int view_count,
                                            const CalibrationViewSource& view,
                                            const std::function<RgbImage()>& reference_view,
                                            const BoardPlacement& reference, const CheckerboardSpec& board);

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
