#pragma once
/// @file
/// The one camera model of the project, shared by the renderer (world -> pixel) and the tracker
/// (pixel -> ray): a pinhole with Brown-Conrady distortion exactly as OpenCV's (k1, k2, p1, p2, k3), so that
/// cv::calibrateCamera recovers what was rendered. Conventions as OpenCV's: the camera looks along its +z,
/// x to the right and y down in the image; pixel (0, 0) is the centre of the top-left pixel. Units: mm, px.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

namespace stylet {

struct CameraIntrinsics {
  int width_px = 640, height_px = 480;
  double fx_px = 554.26, fy_px = 554.26;  ///< focal lengths; 554.26 px is a 60 degree horizontal view at 640
  double cx_px = 319.5, cy_px = 239.5;    ///< principal point
  /// OpenCV's order: k1, k2, p1, p2, k3.
  std::array<double, 5> distortion{0.0, 0.0, 0.0, 0.0, 0.0};

  bool distorted() const;
  /// A focal length giving this horizontal field of view (rad) across the width, principal point centred.
  static CameraIntrinsics fromHorizontalFov(int width_px, int height_px, double horizontal_fov_rad);
};

/// World to camera: x_camera = rotation * x_world + translation_mm (OpenCV's R and t).
struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();

  Eigen::Vector3d centerMm() const { return -rotation.transpose() * translation_mm; }
  /// A camera at eye_mm looking at target_mm; `up` is the world direction that appears up in the image.
  static CameraPose lookAt(const Eigen::Vector3d& eye_mm, const Eigen::Vector3d& target_mm,
                           const Eigen::Vector3d& up);
};

struct Camera {
  std::string name = "camera";
  CameraIntrinsics intrinsics;
  CameraPose pose;

  /// Ideal normalized coordinates (x/z, y/z) to distorted normalized coordinates, OpenCV's formula.
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& ideal) const;
  /// The inverse of distortNormalized by fixed-point iteration (as cv::undistortPoints).
  Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& distorted) const;

  /// Pixel of a world point; nothing when the point is behind the camera. The pixel may lie outside the
  /// image.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world_mm) const;
  /// Pixel of a point given in the camera's own frame (z > 0).
  Eigen::Vector2d projectCameraPoint(const Eigen::Vector3d& camera_mm) const;
  /// The unit world direction of the ray through a (distorted) pixel.
  Eigen::Vector3d rayDirection(const Eigen::Vector2d& pixel) const;
  bool insideImage(const Eigen::Vector2d& pixel, double margin_px = 0.0) const;
};

/// Where the ray through `pixel` meets the plane through plane_point_mm with normal plane_normal; nothing
/// when the ray is parallel to the plane or meets it behind the camera.
std::optional<Eigen::Vector3d> intersectPixelWithPlane(const Camera& camera, const Eigen::Vector2d& pixel,
                                                       const Eigen::Vector3d& plane_point_mm,
                                                       const Eigen::Vector3d& plane_normal);

/// Why a camera cannot be used (non-positive size or focal length, non-finite values, a rotation that is
/// not orthonormal), if it cannot.
std::optional<std::string> cameraProblem(const Camera& camera);

}  // namespace stylet
