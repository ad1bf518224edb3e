#include "anatomy/anatomy_scene.hpp"

#include <algorithm>
#include <limits>

namespace stylet {

double AnatomyScene::tipClearance(std::size_t organ, const Eigen::Vector3d& tip_mm) const {
  return organs_.at(organ).geometry->toPoint(tip_mm).distance_mm - needle_radius_mm_;
}

double AnatomyScene::needleClearance(std::size_t organ,
                                     const std::vector<Eigen::Vector3d>& centerline_mm) const {
  const OrganGeometry& geometry = *organs_.at(organ).geometry;
  if (centerline_mm.size() == 1)
    return geometry.toPoint(centerline_mm.front()).distance_mm - needle_radius_mm_;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < centerline_mm.size(); ++i)
    smallest = std::min(smallest, geometry.toSegment(centerline_mm[i - 1], centerline_mm[i]));
  return smallest - needle_radius_mm_;
}

}  // namespace stylet
