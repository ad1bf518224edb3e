#include "tracking/tip_localization.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace stylet {
namespace {

constexpr double kBehindPx = 12.0;  // a second point on the needle's axis, this far behind the tip

std::optional<TipEstimate> intersectOnPlane(const Camera& camera, const Eigen::Vector2d& tip_px,
                                            const Eigen::Vector2d& axis, const MotionPlane& plane) {
  const auto tip = intersectPixelWithPlane(camera, tip_px, plane.point_mm, plane.normal);
  const auto behind =
      intersectPixelWithPlane(camera, tip_px - kBehindPx * axis, plane.point_mm, plane.normal);
  if (!tip || !behind || (*tip - *behind).norm() < 1e-9) return std::nullopt;
  return TipEstimate{*tip, (*tip - *behind).normalized()};
}

Eigen::Vector2d normalizedIdeal(const Camera& camera, const Eigen::Vector2d& pixel) {
  const CameraIntrinsics& k = camera.intrinsics;
  return camera.undistortNormalized({(pixel.x() - k.cx_px) / k.fx_px, (pixel.y() - k.cy_px) / k.fy_px});
}

std::optional<Eigen::Vector3d> triangulate(const Camera& a, const Eigen::Vector2d& pa, const Camera& b,
                                           const Eigen::Vector2d& pb) {
  cv::Matx34d projection_a, projection_b;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      projection_a(r, c) = a.pose.rotation(r, c);
      projection_b(r, c) = b.pose.rotation(r, c);
    }
    projection_a(r, 3) = a.pose.translation_mm[r];
    projection_b(r, 3) = b.pose.translation_mm[r];
  }
  const Eigen::Vector2d na = normalizedIdeal(a, pa), nb = normalizedIdeal(b, pb);
  cv::Mat homogeneous;
  cv::triangulatePoints(projection_a, projection_b, cv::Mat(cv::Point2d(na.x(), na.y())),
                        cv::Mat(cv::Point2d(nb.x(), nb.y())), homogeneous);
  const double w = homogeneous.at<double>(3);
  if (std::abs(w) < 1e-12) return std::nullopt;
  const Eigen::Vector3d point(homogeneous.at<double>(0) / w, homogeneous.at<double>(1) / w,
                              homogeneous.at<double>(2) / w);
  if (!point.allFinite()) return std::nullopt;
  return point;
}

// The world direction of the needle seen by two views: the line common to the planes through each camera
// centre and its view of the needle's axis.
std::optional<Eigen::Vector3d> directionFromTwoViews(const Camera& a, const TipObservation& oa,
                                                     const Camera& b, const TipObservation& ob) {
  const Eigen::Vector3d na =
      a.rayDirection(oa.tip_px).cross(a.rayDirection(oa.tip_px - kBehindPx * oa.axis)).normalized();
  const Eigen::Vector3d nb =
      b.rayDirection(ob.tip_px).cross(b.rayDirection(ob.tip_px - kBehindPx * ob.axis)).normalized();
  const Eigen::Vector3d d = na.cross(nb);
  if (d.norm() < 1e-6) return std::nullopt;  // the two views see the needle in one plane
  return d.normalized();
}

}  // namespace

Eigen::Vector2d endRimOvershootPx(const Camera& camera, const TipEstimate& tip, double needle_radius_mm) {
  const Eigen::Vector3d view = (tip.position_mm - camera.pose.centerMm()).normalized();
  const Eigen::Vector3d& d = tip.direction;
  const Eigen::Vector3d across_view = d - d.dot(view) * view;
  if (across_view.norm() < 1e-9) return Eigen::Vector2d::Zero();
  const Eigen::Vector3d reach = needle_radius_mm * std::abs(d.dot(view)) * across_view.normalized();
  const auto at_tip = camera.project(tip.position_mm);
  const auto at_rim = camera.project(tip.position_mm + reach);
  if (!at_tip || !at_rim) return Eigen::Vector2d::Zero();
  return *at_rim - *at_tip;
}

std::optional<TipEstimate> locateTipOnPlane(const Camera& camera, const TipObservation& observation,
                                            const MotionPlane& plane, double needle_radius_mm) {
  if (!observation.found()) return std::nullopt;
  const auto first = intersectOnPlane(camera, observation.tip_px, observation.axis, plane);
  if (!first) return std::nullopt;
  const Eigen::Vector2d corrected = observation.tip_px - endRimOvershootPx(camera, *first, needle_radius_mm);
  return intersectOnPlane(camera, corrected, observation.axis, plane);
}

std::optional<TipEstimate> triangulateTip(const Camera& first, const TipObservation& first_observation,
                                          const Camera& second, const TipObservation& second_observation,
                                          double needle_radius_mm) {
  if (!first_observation.found() || !second_observation.found()) return std::nullopt;
  auto direction = directionFromTwoViews(first, first_observation, second, second_observation);
  const auto position = triangulate(first, first_observation.tip_px, second, second_observation.tip_px);
  if (!direction || !position) return std::nullopt;
  // Orient the direction as the first view sees the needle: toward its tip.
  const auto ahead = first.project(*position + *direction), here = first.project(*position);
  if (ahead && here && (*ahead - *here).dot(first_observation.axis) < 0.0) *direction = -*direction;
  const TipEstimate estimate{*position, *direction};
  const Eigen::Vector2d first_px =
      first_observation.tip_px - endRimOvershootPx(first, estimate, needle_radius_mm);
  const Eigen::Vector2d second_px =
      second_observation.tip_px - endRimOvershootPx(second, estimate, needle_radius_mm);
  const auto refined = triangulate(first, first_px, second, second_px);
  if (!refined) return std::nullopt;
  return TipEstimate{*refined, *direction};
}

}  // namespace stylet
