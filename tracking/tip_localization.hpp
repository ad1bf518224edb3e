#pragma once
/// @file
/// From tracked pixels to the tip in mm: on a known plane (one view, the paper's planar experiments) or by
/// triangulation of two views (3-D). Both correct for the needle's end face: a tube of radius r ends in a
/// rim whose silhouette reaches r |d . v| past the centre of its end along the image axis (d the needle's
/// direction, v the viewing ray), which at the image border of the default webcam is 0.25 mm.

#include <Eigen/Core>
#include <optional>

#include "render/camera_model.hpp"
#include "tracking/tip_tracker.hpp"

namespace stylet {

struct TipEstimate {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit, toward the tip
};

struct MotionPlane {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< the default: the paper's planar motion, x = 0
};

/// The tip where the tracked pixel's ray meets the plane; nothing for an observation that was not found or a
/// ray that misses the plane.
std::optional<TipEstimate> locateTipOnPlane(const Camera& camera, const TipObservation& observation,
                                            const MotionPlane& plane, double needle_radius_mm);

/// The tip from two views (OpenCV's linear triangulation of the undistorted pixels), its direction from the
/// two planes that contain each view's needle axis.
std::optional<TipEstimate> triangulateTip(const Camera& first, const TipObservation& first_observation,
                                          const Camera& second, const TipObservation& second_observation,
                                          double needle_radius_mm);

/// How far (px) the silhouette of a tube's end reaches past the projection of its centre in `camera`.
Eigen::Vector2d endRimOvershootPx(const Camera& camera, const TipEstimate& tip, double needle_radius_mm);

}  // namespace stylet
