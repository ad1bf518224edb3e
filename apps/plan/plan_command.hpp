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

/// The options' ranges: segments 1-64, speed 0.1 mm/s up to the scenario's
/// safety.max_insertion_speed_mm_per_s (a faster reference is one the run would clamp), buffer 0-100 mm.
constexpr int kMaxPlanSegments = 64;
constexpr double kMinPlanSpeedMmPerS = 0.1;
constexpr double kMaxPlanBufferMm = 100.0;

/// Why the options are out of range (empty: they are not); NaN is out of every range.
std::string planOptionsProblem(const PlanOptions& options, double max_speed_mm_per_s);

/// 0: a hole reaches the target; 1: none does (each said); 2: bad input (an option out of its range too).
int runPlanCommand(const PlanOptions& options);

}  // namespace stylet
