#pragma once
/// @file
/// Level lines of a sampled function (marching squares): where an organ's distance crosses a level on a
/// grid, as polylines, for drawings.

#include <Eigen/Core>
#include <vector>

namespace stylet {

/// Values on a `columns` x `rows` grid, row after row: value(i, j) = values[j * columns + i].
struct GridSamples {
  int columns = 0, rows = 0;
  std::vector<double> values;
};

/// The lines where the sampled function crosses `level`, in grid coordinates (i, j), the crossings placed
/// by linear interpolation along the grid's edges; a saddle cell is split by its centre's mean value.
/// A line that does not reach the grid's border is closed: its last point repeats its first.
std::vector<std::vector<Eigen::Vector2d>> contourLines(const GridSamples& grid, double level);

}  // namespace stylet
