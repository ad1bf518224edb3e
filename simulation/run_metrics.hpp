#pragma once
/// @file
/// The figures of a run (errors, tensions, solve times, solver statuses, the sensor's own error, real-time
/// behaviour), gathered step by step from the run loop's records: the summary, benchmarks and bindings all
/// get them from here, without writing a file.

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "simulation/closed_loop_run.hpp"

namespace stylet {

/// A change of a tendon's commanded tension above this between two steps counts as a jump: more than a
/// load-cell tension loop with finite bandwidth follows in one 50 ms period.
constexpr double kTensionJumpThresholdN = 1.0;
/// A change at a 1 N rate bound, (applied + 1 N) - applied in doubles, can exceed 1 N by a rounding error.
constexpr double kTensionJumpRoundingN = 1e-9;

/// How smooth one tendon's commanded tension was: from step to step, the first command against the released
/// start (0 N).
struct TensionSmoothness {
  double largest_step_change_N = 0.0;
  double total_variation_N = 0.0;  ///< the sum of |change| over the run
  int jumps = 0;                   ///< steps with a change above kTensionJumpThresholdN
};

struct RunStatistics {
  int rows = 0;
  double final_error_mm = 0.0, max_error_mm = 0.0, rms_error_mm = 0.0, max_tension_N = 0.0;
  Eigen::Vector3d final_position_mm = Eigen::Vector3d::Zero();
  double final_tip_age_s = 0.0;  ///< how old the plant said its final tip was (a tracker's latency; 0: none)
  std::vector<double> solve_times_us;
  std::map<std::string, int> solver_status_counts;
  int solver_failures = 0, unreachable_steps = 0, clamped_steps = 0;
  double simulated_time_s = 0.0;
  std::optional<double> max_insertion_force_N;  ///< when the plant measures it
  /// The sensor's own error: each new valid reading against the true tip when it was acquired (a camera's
  /// tracking error, without its latency).
  double rms_sensing_error_mm = 0.0, max_sensing_error_mm = 0.0;
  int sensed_rows = 0, sensor_invalid_rows = 0;
  std::vector<double> loop_jitter_s;  ///< paced runs, from step 1: lateness against the schedule
  int deadline_misses = 0, overrun_steps = 0;
  int slow_solves = 0;  ///< unpaced runs: updates past the controller deadline (not enforced)
  std::array<TensionSmoothness, 3> tension_smoothness{};  ///< per tendon, of the commands as sent
};

/// Gathers RunStatistics from every step it observes.
class RunMetrics final : public StepObserver {
 public:
  void onStep(const StepRecord& record) override;
  const RunStatistics& statistics() const { return stats_; }

 private:
  RunStatistics stats_;
  double squared_error_sum_ = 0.0, sensing_squared_sum_ = 0.0, first_time_s_ = 0.0;
  Eigen::Vector3d previous_tensions_N_ = Eigen::Vector3d::Zero();
};

/// The value below which `fraction` (0..1) of the values lie, linearly interpolated; 0 for none.
double percentile(std::vector<double> values, double fraction);

}  // namespace stylet
