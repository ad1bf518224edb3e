#include "anatomy/organ_outline.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "anatomy/contour_lines.hpp"

namespace stylet {
namespace {

// A square grid in the plane through `center` covering the organ's bounding ball grown by `reach`, with
// one empty cell around it so that every outline closes inside the grid.
struct PlaneGrid {
  Eigen::Vector3d origin;  // the grid's corner (0, 0)
  Eigen::Vector3d du, dv;  // one cell along u and v
  int samples = 0;         // per side
  Eigen::Vector3d at(int i, int j) const { return origin + i * du + j * dv; }
};

PlaneGrid gridAround(const BoundingBall& ball, double reach, const DrawingPlane& plane,
                     const Eigen::Vector3d& center, int cells) {
  const int n = std::max(cells, 4);
  const double half = ball.radius_mm + reach;
  const double cell = 2.0 * half / n;
  PlaneGrid grid;
  grid.du = cell * plane.u_axis;
  grid.dv = cell * plane.v_axis;
  grid.samples = n + 3;
  // The ball's centre moved into the plane, then to the corner one cell beyond the ball.
  const Eigen::Vector3d normal = plane.u_axis.cross(plane.v_axis);
  const Eigen::Vector3d in_plane = ball.center_mm - normal.dot(ball.center_mm - center) * normal;
  grid.origin = in_plane - (half + cell) * (plane.u_axis + plane.v_axis);
  return grid;
}

GridSamples sample(const PlaneGrid& grid, const auto& value) {
  GridSamples samples{grid.samples, grid.samples, {}};
  samples.values.reserve(static_cast<std::size_t>(grid.samples) * grid.samples);
  for (int j = 0; j < grid.samples; ++j)
    for (int i = 0; i < grid.samples; ++i) samples.values.push_back(value(grid.at(i, j)));
  return samples;
}

}  // namespace

std::vector<PlaneLine> projectedOutline(const OrganGeometry& organ, const DrawingPlane& plane,
                                        double offset_mm, int cells) {
  const BoundingBall ball = organ.boundingBall();
  const Eigen::Vector3d normal = plane.u_axis.cross(plane.v_axis);
  const double reach = std::max(offset_mm, 0.0);
  const PlaneGrid grid = gridAround(ball, reach, plane, ball.center_mm, cells);
  // Along each line of sight, the smallest distance of any of its points within the ball.
  const double depth = ball.radius_mm + reach + 1.0;
  const GridSamples samples = sample(grid, [&](const Eigen::Vector3d& p) {
    return organ.toSegment(p - depth * normal, p + depth * normal);
  });
  std::vector<PlaneLine> lines;
  for (const auto& line : contourLines(samples, std::max(offset_mm, 0.01))) {
    PlaneLine drawn;
    for (const Eigen::Vector2d& g : line) {
      const Eigen::Vector3d p = grid.origin + g.x() * grid.du + g.y() * grid.dv;
      drawn.emplace_back(p.dot(plane.u_axis), p.dot(plane.v_axis));
    }
    lines.push_back(std::move(drawn));
  }
  return lines;
}

std::vector<SpaceLine> crossSection(const OrganGeometry& organ, const DrawingPlane& plane,
                                    const Eigen::Vector3d& point_mm, int cells) {
  const PlaneGrid grid = gridAround(organ.boundingBall(), 0.0, plane, point_mm, cells);
  const GridSamples samples =
      sample(grid, [&](const Eigen::Vector3d& p) { return organ.toPoint(p).distance_mm; });
  std::vector<SpaceLine> lines;
  for (const auto& line : contourLines(samples, 0.0)) {
    SpaceLine drawn;
    for (const Eigen::Vector2d& g : line) drawn.push_back(grid.origin + g.x() * grid.du + g.y() * grid.dv);
    lines.push_back(std::move(drawn));
  }
  return lines;
}

}  // namespace stylet
