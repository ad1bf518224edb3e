#include "apps/run/organ_plot_outlines.hpp"

namespace stylet {

OrganPlotOutlines organPlotOutlines(const OrganAtRisk& organ) {
  OrganPlotOutlines o;
  o.name = organ.name;
  o.margin_mm = organ.margin_mm;
  const OrganGeometry& g = *organ.geometry;
  const BoundingBall ball = g.boundingBall();
  o.label_mm = ball.center_mm;
  const DrawingPlane zx{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()};
  const DrawingPlane zy{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  const DrawingPlane xy{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  o.zx = projectedOutline(g, zx, 0.0);
  o.zx_margin = projectedOutline(g, zx, organ.margin_mm);
  o.zy = projectedOutline(g, zy, 0.0);
  o.zy_margin = projectedOutline(g, zy, organ.margin_mm);
  const auto addRings = [&o](std::vector<SpaceLine> rings) {
    for (SpaceLine& ring : rings) o.rings.push_back(std::move(ring));
  };
  for (const double f : {-0.75, -0.4, 0.0, 0.4, 0.75})
    addRings(crossSection(g, xy, ball.center_mm + f * ball.radius_mm * Eigen::Vector3d::UnitZ(), 48));
  addRings(crossSection(g, zx, ball.center_mm, 64));
  addRings(crossSection(g, zy, ball.center_mm, 64));
  return o;
}

}  // namespace stylet
