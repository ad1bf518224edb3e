#pragma once
/// @file
/// Planning one entry: from a hole's start (position, direction), an open-loop tension profile (constant
/// tensions over a few equal lengths of insertion) that brings the tip to the target with the largest
/// clearance from every obstacle the plant can bend around. The tip follows the geometric model (eqs. 1-7,
/// exact steps) with the tension mapping's forward curvature, so the plan stays within what the tendons
/// reach. Solved with NLopt's COBYLA (the smallest clearance along a path is not smooth), from several
/// starts.

#include <Eigen/Core>
#include <vector>

#include "controller/clearance_constraint.hpp"
#include "controller/geometric_model.hpp"
#include "controller/tension_mapping.hpp"

namespace stylet {

struct EntryPlanSettings {
  int segments = 4;                        ///< lengths of constant tension
  double insertion_speed_mm_per_s = 10.0;  ///< of the planned path (its timing)
  double path_step_mm = 0.5;               ///< resolution of the path and its clearances
  double reach_tolerance_mm = 0.5;         ///< a plan ending farther from the target does not reach it
  int max_evaluations_per_start = 3000;
};

struct EntryPlan {
  bool reachable = false;  ///< ends within reach_tolerance_mm and keeps every required distance
  double final_error_mm = 0.0;
  /// Per constraint: the smallest (distance - required) along the path [mm]; >= 0 keeps it.
  std::vector<double> slack_mm;
  double length_mm = 0.0;                   ///< of insertion
  std::vector<Eigen::Vector3d> tensions_N;  ///< one per segment, in insertion order
  std::vector<Eigen::Vector3d> path_mm;     ///< the tip every path_step_mm, from the start
  double step_time_s = 0.0;                 ///< between consecutive path points at the planned speed
  int evaluations = 0;
};

/// Throws std::invalid_argument on bad settings or a target behind the start.
EntryPlan planEntry(const TipState& start, const Eigen::Vector3d& target_mm,
                    const std::vector<ClearanceConstraint>& constraints, const TensionMapping& mapping,
                    const EntryPlanSettings& settings = {});

}  // namespace stylet
