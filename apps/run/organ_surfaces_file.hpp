#pragma once
/// @file
/// organs.csv: each organ at risk's surface as triangles in the run's frame (anatomy/organ_surface.hpp),
/// written when a run with organs that records video (outputs.video) starts, so that `stylet video` draws
/// them from the run folder alone. One row a triangle:
/// organ,margin_mm,x1_mm,y1_mm,z1_mm,x2_mm,y2_mm,z2_mm,x3_mm,y3_mm,z3_mm.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "anatomy/organ_at_risk.hpp"

namespace stylet {

struct OrganDrawing {
  std::string name;
  double margin_mm = 0.0;
  std::vector<Eigen::Vector3d> corners_mm;  ///< three a triangle, counter-clockwise seen from outside
};

/// Throws OutputError.
void writeOrganSurfaces(const std::filesystem::path& file, const std::vector<OrganAtRisk>& organs);

/// The organs in the file's order. Throws RunDataError naming the file and line of anything malformed.
std::vector<OrganDrawing> readOrganSurfaces(const std::filesystem::path& file);

}  // namespace stylet
