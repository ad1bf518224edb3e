#pragma once
/// @file
/// A brachytherapy template (Syed-Neblett style): a grid of parallel entry holes, rows lettered A, B, ...
/// and columns numbered 1, 2, ..., centred on its origin. A needle enters through one hole along the
/// template's axis; the run's frame is that hole's: origin at the hole, z along the axis, x along a row.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace stylet {

struct TemplateHole {
  int row = 0, column = 0;  ///< from 0
  std::string label;        ///< "C4": row letter, column number from 1
};

struct InsertionTemplate {
  int rows = 1, columns = 1;
  double spacing_mm = 5.0;
  Eigen::Vector3d origin_mm = Eigen::Vector3d::Zero();       ///< the grid's centre, patient frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< insertion direction, patient frame
  Eigen::Vector3d row_direction = Eigen::Vector3d::UnitX();  ///< along a row (columns grow), patient frame

  /// Why the grid is not usable (axis and row direction parallel or zero, counts, spacing); empty if it is.
  std::string problem() const;
  /// The hole a label names, or nothing when the label is malformed or outside the grid.
  std::optional<TemplateHole> hole(const std::string& label) const;
  TemplateHole hole(int row, int column) const;
  /// The hole's frame in the patient frame: columns x (row direction), y, z (axis).
  Eigen::Matrix3d rotation() const;
  Eigen::Vector3d holePosition(const TemplateHole& hole) const;
};

/// Labels of every hole, row by row ("A1, A2, ...").
std::string holeRangeText(const InsertionTemplate& grid);

}  // namespace stylet
