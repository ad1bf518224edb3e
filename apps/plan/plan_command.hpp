#pragma once
/// @file
/// `stylet plan SCENARIO`: over every hole of the scenario's template, an entry to anatomy.target_mm that
/// keeps the largest clearance from the organs at risk within the tendons' reach (controller/entry_planner),
/// reported per hole (reachable, predicted clearance per organ, predicted final error); the best hole's path
/// is written as a reference with a scenario that follows it (planned.yaml, for `stylet run`).

#include <string>
#include <vector>

namespace stylet {

struct PlanOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out_dir;  ///< empty: results/plan/<scenario name>
  int segments = 4;
  double speed_mm_per_s = 10.0;
  double buffer_mm = 0.5;  ///< kept beyond each margin, for the controller's own buffer and the plant
};

/// 0: a hole reaches the target; 1: none does (each said); 2: bad input.
int runPlanCommand(const PlanOptions& options);

}  // namespace stylet
