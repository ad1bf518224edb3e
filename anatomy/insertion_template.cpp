#include "anatomy/insertion_template.hpp"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>

namespace stylet {

std::string InsertionTemplate::problem() const {
  if (rows < 1 || rows > 26) return "rows must be 1 to 26 (lettered A to Z)";
  if (columns < 1) return "columns must be at least 1";
  if (!(spacing_mm > 0.0) || !std::isfinite(spacing_mm)) return "spacing_mm must be finite and > 0";
  if (!origin_mm.allFinite() || !axis.allFinite() || !row_direction.allFinite()) return "not finite";
  if (!(axis.norm() > 0.0)) return "axis is zero";
  const Eigen::Vector3d along_row = row_direction - row_direction.dot(axis.normalized()) * axis.normalized();
  if (!(along_row.norm() > 1e-6 * row_direction.norm())) return "row_direction is parallel to axis (or zero)";
  return "";
}

Eigen::Matrix3d InsertionTemplate::rotation() const {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = (row_direction - row_direction.dot(z) * z).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

TemplateHole InsertionTemplate::hole(int row, int column) const {
  return {row, column, std::string(1, static_cast<char>('A' + row)) + std::to_string(column + 1)};
}

std::optional<TemplateHole> InsertionTemplate::hole(const std::string& label) const {
  if (label.size() < 2 || !std::isalpha(static_cast<unsigned char>(label[0]))) return std::nullopt;
  const int row = std::toupper(static_cast<unsigned char>(label[0])) - 'A';
  int column = 0;
  for (std::size_t i = 1; i < label.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(label[i])) || column > 100000) return std::nullopt;
    column = 10 * column + (label[i] - '0');
  }
  if (row < 0 || row >= rows || column < 1 || column > columns) return std::nullopt;
  return hole(row, column - 1);
}

Eigen::Vector3d InsertionTemplate::holePosition(const TemplateHole& hole) const {
  const Eigen::Matrix3d r = rotation();
  const double x = (hole.column - 0.5 * (columns - 1)) * spacing_mm;
  const double y = (hole.row - 0.5 * (rows - 1)) * spacing_mm;
  return origin_mm + x * r.col(0) + y * r.col(1);
}

std::string holeRangeText(const InsertionTemplate& grid) {
  return grid.hole(0, 0).label + " to " + grid.hole(grid.rows - 1, grid.columns - 1).label;
}

}  // namespace stylet
