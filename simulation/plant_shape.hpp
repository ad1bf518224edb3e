#pragma once
/// @file
/// What a plant tells of its shape, for plots, renders and a camera sensor: the centerline drawn as a tube,
/// each rigid body's frame, length and radius, and each tendon's routed points. Units: mm.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace stylet {

struct ShapeBody {
  enum class Kind { link, disk };
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();            ///< the body frame's origin
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to world; the body's axis is z
  double length_mm = 0.0;                                           ///< along the body's z from its origin
  double radius_mm = 0.0;
  Kind kind = Kind::link;
};

struct PlantShape {
  std::vector<Eigen::Vector3d> centerline_mm;  ///< base first, tip last
  double centerline_radius_mm = 0.0;
  std::vector<ShapeBody> bodies;
  std::vector<std::vector<Eigen::Vector3d>> tendons_mm;  ///< one routed polyline per tendon

  bool empty() const { return centerline_mm.empty() && bodies.empty() && tendons_mm.empty(); }
  void clear() {
    centerline_mm.clear();
    bodies.clear();
    tendons_mm.clear();
    centerline_radius_mm = 0.0;
  }
};

}  // namespace stylet
