#include "simulation/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace stylet {

void RunMetrics::onStep(const StepRecord& r) {
  const Measurement& t = r.truth;
  const Command& c = r.command;
  const std::string status = r.final_row ? "final" : r.report.status_name;
  if (stats_.rows == 0) first_time_s_ = t.time_s;  // a device's clock does not start at 0
  ++stats_.rows;
  stats_.final_error_mm = r.error_mm;
  stats_.final_position_mm = t.tip_position_mm;
  stats_.final_tip_age_s = t.tip_age_s;
  stats_.max_error_mm = std::max(stats_.max_error_mm, r.error_mm);
  squared_error_sum_ += r.error_mm * r.error_mm;
  stats_.rms_error_mm = std::sqrt(squared_error_sum_ / stats_.rows);
  if (r.sensor_valid && r.sensor_fresh && r.sensor_truth_mm) {
    const double sensing_error = (r.measured.tip_position_mm - *r.sensor_truth_mm).norm();
    sensing_squared_sum_ += sensing_error * sensing_error;
    ++stats_.sensed_rows;
    stats_.rms_sensing_error_mm = std::sqrt(sensing_squared_sum_ / stats_.sensed_rows);
    stats_.max_sensing_error_mm = std::max(stats_.max_sensing_error_mm, sensing_error);
  }
  if (!r.sensor_valid) ++stats_.sensor_invalid_rows;
  stats_.simulated_time_s = t.time_s - first_time_s_;
  if (r.step > 0) stats_.loop_jitter_s.push_back(r.loop_jitter_s);
  if (r.deadline_missed) ++stats_.deadline_misses;
  if (r.overrun) ++stats_.overrun_steps;
  if (r.slow_solve) ++stats_.slow_solves;
  if (t.has_insertion_force)
    stats_.max_insertion_force_N = std::max(stats_.max_insertion_force_N.value_or(0.0), t.insertion_force_N);
  if (r.final_row || status.empty()) return;
  stats_.max_tension_N = std::max(stats_.max_tension_N, c.tendon_tensions_N.maxCoeff());
  for (int j = 0; j < 3; ++j) {
    TensionSmoothness& tendon = stats_.tension_smoothness[static_cast<std::size_t>(j)];
    const double change = std::abs(c.tendon_tensions_N(j) - previous_tensions_N_(j));
    tendon.largest_step_change_N = std::max(tendon.largest_step_change_N, change);
    tendon.total_variation_N += change;
    if (change > kTensionJumpThresholdN + kTensionJumpRoundingN) ++tendon.jumps;
  }
  previous_tensions_N_ = c.tendon_tensions_N;
  stats_.solve_times_us.push_back(r.solve_time_us);
  ++stats_.solver_status_counts[status];
  if (r.report.solver_failed) ++stats_.solver_failures;
  if (r.report.tensions_unreachable) ++stats_.unreachable_steps;
  if (r.clamped) ++stats_.clamped_steps;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = fraction * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  return values[lower] + (position - static_cast<double>(lower)) * (values[upper] - values[lower]);
}

}  // namespace stylet
