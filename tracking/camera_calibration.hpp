#pragma once
/// @file
/// Camera calibration as on the bench, with OpenCV: checkerboard corners found to sub-pixel precision in
/// several views give the intrinsics and distortion (cv::calibrateCamera, OpenCV's five-coefficient model),
/// and one view of a board lying at a known place in the world gives the camera's pose (cv::solvePnP).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "render/camera_model.hpp"
#include "render/rgb_image.hpp"

namespace stylet {

/// A board of (inner_columns + 1) x (inner_rows + 1) squares; the square at its origin corner is dark. With
/// inner_columns + inner_rows odd the opposite corner square is light, which tells the board's two ends
/// apart.
struct CheckerboardSpec {
  int inner_columns = 9, inner_rows = 6;
  double square_mm = 15.0;
  /// The inner corners in the board's own frame, row by row: corner (row i, column j) at (j, i, 0) squares.
  std::vector<Eigen::Vector3d> cornerPositions() const;
  /// Why the board cannot be used (too few corners, an even corner sum, a bad square size), if it cannot.
  std::optional<std::string> problem() const;
};

/// Where a board lies in the world: its first inner corner (the inner corner of the dark origin square) and
/// the world directions of its columns (u) and rows (v).
struct BoardPlacement {
  Eigen::Vector3d first_corner_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_axis = Eigen::Vector3d::UnitZ(), v_axis = Eigen::Vector3d::UnitY();
  Eigen::Vector3d world(const Eigen::Vector3d& board_mm) const {
    return first_corner_mm + board_mm.x() * u_axis + board_mm.y() * v_axis;
  }
};

/// The board's inner corners in the image, in cornerPositions() order (the dark origin square decides which
/// end is first), refined to sub-pixel; nothing when the whole board is not found.
std::optional<std::vector<Eigen::Vector2d>> findCheckerboard(const RgbImage& image,
                                                             const CheckerboardSpec& board);

struct IntrinsicCalibration {
  CameraIntrinsics intrinsics;
  double rms_reprojection_px = 0.0;
  int views = 0;
};

/// Throws std::invalid_argument with fewer than 3 views or when OpenCV cannot calibrate.
IntrinsicCalibration calibrateIntrinsics(const std::vector<std::vector<Eigen::Vector2d>>& views,
                                         const CheckerboardSpec& board, int width_px, int height_px);

/// The camera's world pose from one view of a board at a known placement; also its RMS reprojection (px).
CameraPose estimatePoseFromBoard(const std::vector<Eigen::Vector2d>& corners, const CheckerboardSpec& board,
                                 const BoardPlacement& placement, const CameraIntrinsics& intrinsics,
                                 double* rms_reprojection_px = nullptr);

}  // namespace stylet
