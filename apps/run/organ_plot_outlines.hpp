#pragma once
/// @file
/// What a run's path plot (path_3d.png) draws of each organ at risk, computed from its exact distance
/// (anatomy/organ_outline.hpp): cross-sections as rings in the 3-D view, and in the two camera planes (z-x,
/// the side camera's; z-y, the top camera's) the outline of its projection and, dashed, of its margin.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "anatomy/organ_at_risk.hpp"
#include "anatomy/organ_outline.hpp"

namespace stylet {

struct OrganPlotOutlines {
  std::string name;
  double margin_mm = 0.0;
  std::vector<SpaceLine> rings;                        ///< sections across z and along it, through the organ
  std::vector<PlaneLine> zx, zx_margin;                ///< (z, x) [mm]
  std::vector<PlaneLine> zy, zy_margin;                ///< (z, y) [mm]
  Eigen::Vector3d label_mm = Eigen::Vector3d::Zero();  ///< where its name goes: its bounding ball's centre
};

/// The organ's outlines (about 80 x 80 samples a view: well under a second for a primitive, a few for a
/// 10^4-triangle mesh).
OrganPlotOutlines organPlotOutlines(const OrganAtRisk& organ);

}  // namespace stylet
