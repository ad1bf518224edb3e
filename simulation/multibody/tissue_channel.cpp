#include "simulation/multibody/tissue_channel.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace stylet {

TissueChannel::TissueChannel(const Eigen::Vector3d& surface_point_mm, const Eigen::Vector3d& front_mm) {
  points_.push_back(surface_point_mm);
  arc_mm_.push_back(0.0);
  append(front_mm);
}

void TissueChannel::append(const Eigen::Vector3d& point_mm) {
  const double step = (point_mm - points_.back()).norm();
  if (!(step > 1e-9)) return;
  points_.push_back(point_mm);
  arc_mm_.push_back(arc_mm_.back() + step);
}

TissueChannel::Projection TissueChannel::project(const Eigen::Vector3d& p, double expected_arc_mm,
                                                 double window_mm) const {
  if (points_.size() == 1) return {points_.front(), Eigen::Vector3d::UnitZ()};
  const auto lower = std::lower_bound(arc_mm_.begin(), arc_mm_.end(), expected_arc_mm - window_mm);
  const auto upper = std::upper_bound(arc_mm_.begin(), arc_mm_.end(), expected_arc_mm + window_mm);
  std::size_t first = static_cast<std::size_t>(std::max<std::ptrdiff_t>(lower - arc_mm_.begin() - 1, 0));
  std::size_t last =
      std::min<std::size_t>(static_cast<std::size_t>(upper - arc_mm_.begin()), points_.size() - 1);
  if (last <= first) last = std::min(first + 1, points_.size() - 1), first = last - 1;
  // The distance to the segments falls and rises once along a channel much wider in curvature radius than
  // the offsets it holds: descend from the segment at the expected arc in each direction, within the window.
  const auto closestOn = [&](std::size_t i, double& distance) {
    const Eigen::Vector3d a = points_[i], segment = points_[i + 1] - points_[i];
    const double length = arc_mm_[i + 1] - arc_mm_[i];
    const Eigen::Vector3d tangent = segment / length;
    const double along = std::clamp((p - a).dot(tangent), 0.0, length);
    const Eigen::Vector3d closest = a + along * tangent;
    distance = (p - closest).squaredNorm();
    return Projection{closest, tangent};
  };
  const auto at = std::upper_bound(arc_mm_.begin(), arc_mm_.end(), expected_arc_mm);
  const std::size_t start = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(at - arc_mm_.begin() - 1, 0)), first, last - 1);
  double best_distance = 0.0, distance = 0.0;
  Projection best = closestOn(start, best_distance);
  for (std::size_t i = start + 1; i < last; ++i) {
    const Projection candidate = closestOn(i, distance);
    if (!(distance < best_distance)) break;
    best = candidate, best_distance = distance;
  }
  for (std::size_t i = start; i-- > first;) {
    const Projection candidate = closestOn(i, distance);
    if (!(distance < best_distance)) break;
    best = candidate, best_distance = distance;
  }
  return best;
}

}  // namespace stylet
