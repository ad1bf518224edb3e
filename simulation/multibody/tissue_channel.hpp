#pragma once
/// @file
/// The channel the tip has cut through the tissue: a polyline from the tissue surface to the cut front,
/// with arc lengths, and closest-point queries for the lateral tissue springs. Units: mm.

#include <Eigen/Core>
#include <vector>

namespace stylet {

class TissueChannel {
 public:
  /// A straight channel from surface_point to front (pre-cut); they may coincide (nothing cut yet).
  TissueChannel(const Eigen::Vector3d& surface_point_mm, const Eigen::Vector3d& front_mm);

  /// The cut front advances to point (ignored when it is not ahead of the front).
  void append(const Eigen::Vector3d& point_mm);
  double lengthMm() const { return arc_mm_.back(); }
  const Eigen::Vector3d& front() const { return points_.back(); }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }

  struct Projection {
    Eigen::Vector3d point_mm;  ///< closest channel point
    Eigen::Vector3d tangent;   ///< unit channel direction there
  };
  /// Closest point to p among the segments within window_mm of arc position expected_arc_mm.
  Projection project(const Eigen::Vector3d& p, double expected_arc_mm, double window_mm) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> arc_mm_;  ///< arc length from the surface to each point
};

}  // namespace stylet
