#include "apps/run/step_log.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stylet {

StepLog::StepLog(const std::filesystem::path& csv_path) : csv_(csv_path) {
  csv_ << "step,time_s,x_mm,y_mm,z_mm,dx,dy,dz,ref_x_mm,ref_y_mm,ref_z_mm,error_mm,meas_x_mm,meas_y_mm,meas_"
          "z_mm,"
          "u_s_mm_per_s,u_x_rad_per_s,u_y_rad_per_s,tension1_N,tension2_N,tension3_N,stage_mm,"
          "solver_iterations,solve_time_us,cost,status,unreachable,clamped,insertion_force_N,sensor_status,"
          "sensor_"
          "latency_s,sensed_true_x_mm,sensed_true_y_mm,sensed_true_z_mm,measured_tension1_N,"
          "measured_tension2_N,measured_tension3_N,wall_time_s,loop_jitter_s,deadline_missed,overrun\n";
  csv_.stream().precision(10);
}

void StepLog::onStep(const StepRecord& r) {
  const Measurement& t = r.truth;
  const Command& c = r.command;
  const std::string status = r.final_row ? "final" : r.report.status_name;
  csv_ << r.step << ',' << t.time_s << ',' << t.tip_position_mm.x() << ',' << t.tip_position_mm.y() << ','
       << t.tip_position_mm.z() << ',' << t.tip_direction.x() << ',' << t.tip_direction.y() << ','
       << t.tip_direction.z() << ',' << r.reference_mm.x() << ',' << r.reference_mm.y() << ','
       << r.reference_mm.z() << ',' << r.error_mm << ',' << r.measured.tip_position_mm.x() << ','
       << r.measured.tip_position_mm.y() << ',' << r.measured.tip_position_mm.z() << ',' << c.virtual_input(0)
       << ',' << c.virtual_input(1) << ',' << c.virtual_input(2) << ',' << c.tendon_tensions_N(0) << ','
       << c.tendon_tensions_N(1) << ',' << c.tendon_tensions_N(2) << ',' << t.stage_position_mm << ','
       << r.report.iterations << ',' << r.solve_time_us << ',' << r.report.cost << ',' << status << ','
       << int(r.report.tensions_unreachable) << ',' << int(r.clamped) << ',';
  if (t.has_insertion_force) csv_ << t.insertion_force_N;  // empty when the plant does not measure it
  csv_ << ',' << r.sensor_status << ',' << r.sensor_latency_s << ',';
  if (r.sensor_truth_mm)  // the true tip when the reading was taken: the sensor's own error, without delay
    csv_ << r.sensor_truth_mm->x() << ',' << r.sensor_truth_mm->y() << ',' << r.sensor_truth_mm->z();
  else
    csv_ << ",,";
  csv_ << ',';
  if (t.has_tendon_tensions)  // what the plant measures (load cells on the bench)
    csv_ << t.tendon_tensions_N(0) << ',' << t.tendon_tensions_N(1) << ',' << t.tendon_tensions_N(2);
  else
    csv_ << ",,";
  csv_ << ',' << r.wall_time_s << ',' << r.loop_jitter_s << ',' << int(r.deadline_missed) << ','
       << int(r.overrun) << '\n';
  csv_.flush();  // an interrupted run keeps its rows

  if (stats_.rows == 0) first_time_s_ = t.time_s;  // a device's clock does not start at 0
  ++stats_.rows;
  stats_.final_error_mm = r.error_mm;
  stats_.final_position_mm = t.tip_position_mm;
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
  if (t.has_insertion_force)
    stats_.max_insertion_force_N = std::max(stats_.max_insertion_force_N.value_or(0.0), t.insertion_force_N);
  if (r.final_row || status.empty()) return;
  stats_.max_tension_N = std::max(stats_.max_tension_N, c.tendon_tensions_N.maxCoeff());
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
