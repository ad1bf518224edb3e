#include "render/camera_model.hpp"

#include <cmath>
#include <sstream>

namespace stylet {

bool CameraIntrinsics::distorted() const {
  for (const double coefficient : distortion)
    if (coefficient != 0.0) return true;
  return false;
}

CameraIntrinsics CameraIntrinsics::fromHorizontalFov(int width_px, int height_px, double horizontal_fov_rad) {
  CameraIntrinsics k;
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx_px = k.fy_px = 0.5 * width_px / std::tan(0.5 * horizontal_fov_rad);
  k.cx_px = 0.5 * (width_px - 1);
  k.cy_px = 0.5 * (height_px - 1);
  return k;
}

CameraPose CameraPose::lookAt(const Eigen::Vector3d& eye_mm, const Eigen::Vector3d& target_mm,
                              const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = (target_mm - eye_mm).normalized();  // camera +z
  const Eigen::Vector3d right = forward.cross(up).normalized();       // camera +x
  const Eigen::Vector3d down = forward.cross(right).normalized();     // camera +y (image down)
  CameraPose pose;
  pose.rotation.row(0) = right.transpose();
  pose.rotation.row(1) = down.transpose();
  pose.rotation.row(2) = forward.transpose();
  pose.translation_mm = -pose.rotation * eye_mm;
  return pose;
}

Eigen::Vector2d Camera::distortNormalized(const Eigen::Vector2d& p) const {
  const auto& [k1, k2, p1, p2, k3] = intrinsics.distortion;
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Vector2d Camera::undistortNormalized(const Eigen::Vector2d& distorted) const {
  if (!intrinsics.distorted()) return distorted;
  // Newton's method on distort(p) = distorted with a finite-difference Jacobian; starts at the distorted
  // point, which is close for webcam-like distortion.
  Eigen::Vector2d p = distorted;
  constexpr double h = 1e-7;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Vector2d residual = distortNormalized(p) - distorted;
    if (residual.norm() < 1e-14) break;
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = (distortNormalized(p + Eigen::Vector2d(h, 0)) - distortNormalized(p)) / h;
    jacobian.col(1) = (distortNormalized(p + Eigen::Vector2d(0, h)) - distortNormalized(p)) / h;
    p -= jacobian.partialPivLu().solve(residual);
  }
  return p;
}

Eigen::Vector2d Camera::projectCameraPoint(const Eigen::Vector3d& c) const {
  const Eigen::Vector2d d = distortNormalized({c.x() / c.z(), c.y() / c.z()});
  return {intrinsics.fx_px * d.x() + intrinsics.cx_px, intrinsics.fy_px * d.y() + intrinsics.cy_px};
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world_mm) const {
  const Eigen::Vector3d c = pose.rotation * world_mm + pose.translation_mm;
  if (c.z() <= 1e-9) return std::nullopt;
  return projectCameraPoint(c);
}

Eigen::Vector3d Camera::rayDirection(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d distorted((pixel.x() - intrinsics.cx_px) / intrinsics.fx_px,
                                  (pixel.y() - intrinsics.cy_px) / intrinsics.fy_px);
  const Eigen::Vector2d ideal = undistortNormalized(distorted);
  return (pose.rotation.transpose() * Eigen::Vector3d(ideal.x(), ideal.y(), 1.0)).normalized();
}

bool Camera::insideImage(const Eigen::Vector2d& pixel, double margin_px) const {
  return pixel.x() >= -0.5 + margin_px && pixel.y() >= -0.5 + margin_px &&
         pixel.x() <= intrinsics.width_px - 0.5 - margin_px &&
         pixel.y() <= intrinsics.height_px - 0.5 - margin_px;
}

std::optional<Eigen::Vector3d> intersectPixelWithPlane(const Camera& camera, const Eigen::Vector2d& pixel,
                                                       const Eigen::Vector3d& plane_point_mm,
                                                       const Eigen::Vector3d& plane_normal) {
  const Eigen::Vector3d origin = camera.pose.centerMm();
  const Eigen::Vector3d direction = camera.rayDirection(pixel);
  const double facing = direction.dot(plane_normal);
  if (std::abs(facing) < 1e-9) return std::nullopt;
  const double distance = (plane_point_mm - origin).dot(plane_normal) / facing;
  if (distance <= 0.0) return std::nullopt;
  return origin + distance * direction;
}

std::optional<std::string> cameraProblem(const Camera& camera) {
  const CameraIntrinsics& k = camera.intrinsics;
  std::ostringstream why;
  if (k.width_px < 16 || k.height_px < 16 || k.width_px > 8192 || k.height_px > 8192) {
    why << "image size " << k.width_px << "x" << k.height_px << " px is outside 16..8192 px";
    return why.str();
  }
  if (!(std::isfinite(k.fx_px) && std::isfinite(k.fy_px) && k.fx_px > 0.0 && k.fy_px > 0.0))
    return "focal lengths fx_px, fy_px must be finite and positive";
  if (!(std::isfinite(k.cx_px) && std::isfinite(k.cy_px)))
    return "principal point cx_px, cy_px must be finite";
  for (const double coefficient : k.distortion)
    if (!std::isfinite(coefficient) || std::abs(coefficient) > 10.0)
      return "distortion coefficients must be finite and within +-10";
  if (!camera.pose.rotation.allFinite() || !camera.pose.translation_mm.allFinite())
    return "pose must be finite";
  const double orthonormality =
      (camera.pose.rotation * camera.pose.rotation.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (orthonormality > 1e-6 || camera.pose.rotation.determinant() < 0.0)
    return "pose rotation is not a rotation matrix (orthonormal, determinant +1)";
  return std::nullopt;
}

}  // namespace stylet
