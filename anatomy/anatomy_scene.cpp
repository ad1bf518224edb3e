#include "anatomy/anatomy_scene.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace stylet {

double AnatomyScene::tipClearance(std::size_t organ, const Eigen::Vector3d& tip_mm) const {
  return organs_.at(organ).geometry->toPoint(tip_mm).distance_mm - needle_radius_mm_;
}

double AnatomyScene::needleClearance(std::size_t organ,
                                     const std::vector<Eigen::Vector3d>& centerline_mm) const {
  const OrganGeometry& geometry = *organs_.at(organ).geometry;
  if (centerline_mm.size() == 1)
    return geometry.toPoint(centerline_mm.front()).distance_mm - needle_radius_mm_;
  // Segments whose distance to the organ's bounding ball already exceeds the best so far are skipped: the
  // ball's distance bounds the organ's from below. Nearest first, so that most are.
  const BoundingBall ball = geometry.boundingBall();
  std::vector<std::pair<double, std::size_t>> bounds;
  bounds.reserve(centerline_mm.size());
  for (std::size_t i = 1; i < centerline_mm.size(); ++i) {
    const Eigen::Vector3d a = centerline_mm[i - 1], ab = centerline_mm[i] - a;
    const double length2 = ab.squaredNorm();
    const double s = length2 > 0.0 ? std::clamp((ball.center_mm - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    bounds.emplace_back((a + s * ab - ball.center_mm).norm() - ball.radius_mm, i);
  }
  std::sort(bounds.begin(), bounds.end());
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& [bound, i] : bounds) {
    if (bound >= smallest) break;
    smallest = std::min(smallest, geometry.toSegment(centerline_mm[i - 1], centerline_mm[i]));
  }
  return smallest - needle_radius_mm_;
}

Eigen::Vector3d seenFromHole(const Eigen::Vector3d& patient_mm, const InsertionTemplate& grid,
                             const TemplateHole& hole) {
  return grid.rotation().transpose() * (patient_mm - grid.holePosition(hole));
}

AnatomyScene sceneSeenFromHole(const std::vector<OrganAtRisk>& organs, const InsertionTemplate& grid,
                               const TemplateHole& hole, double needle_radius_mm,
                               const MeshOrganFactory& meshes) {
  const Eigen::Matrix3d to_hole = grid.rotation().transpose();
  const Eigen::Vector3d shift = -to_hole * grid.holePosition(hole);
  std::vector<OrganAtRisk> moved;
  for (const OrganAtRisk& organ : organs) moved.push_back(movedOrgan(organ, to_hole, shift, meshes));
  return AnatomyScene(std::move(moved), needle_radius_mm);
}

}  // namespace stylet
