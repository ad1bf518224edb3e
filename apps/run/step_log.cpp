#include "apps/run/step_log.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace stylet {
namespace {

// log.csv's columns, in order.
constexpr const char* kLogCsvHeader =
    "step,time_s,x_mm,y_mm,z_mm,dx,dy,dz,ref_x_mm,ref_y_mm,ref_z_mm,error_mm,meas_x_mm,meas_y_mm,meas_"
    "z_mm,"
    "u_s_mm_per_s,u_x_rad_per_s,u_y_rad_per_s,tension1_N,tension2_N,tension3_N,stage_mm,"
    "solver_iterations,cost,status,unreachable,clamped,insertion_force_N,sensor_status,"
    "sensor_"
    "latency_s,sensed_true_x_mm,sensed_true_y_mm,sensed_true_z_mm,measured_tension1_N,"
    "measured_tension2_N,measured_tension3_N";

}  // namespace

int logCsvColumn(std::string_view name) {
  std::string_view header = kLogCsvHeader;
  for (int column = 1; !header.empty(); ++column) {
    const std::size_t comma = std::min(header.find(','), header.size());
    if (header.substr(0, comma) == name) return column;
    header.remove_prefix(std::min(comma + 1, header.size()));
  }
  throw std::out_of_range("log.csv has no column " + std::string(name));
}

StepLog::StepLog(const std::filesystem::path& csv_path, const std::filesystem::path& timing_csv_path,
                 StepObserver& next)
    : csv_(csv_path), timing_(timing_csv_path), next_(next) {
  csv_ << kLogCsvHeader << "\n";
  csv_.stream().precision(10);
  timing_ << "step,solve_time_us,wall_time_s,loop_jitter_s,deadline_missed,overrun\n";
  timing_.stream().precision(10);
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
       << r.report.iterations << ',' << r.report.cost << ',' << status << ','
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
  csv_ << '\n';
  csv_.flush();  // an interrupted run keeps its rows
  timing_ << r.step << ',' << r.solve_time_us << ',' << r.wall_time_s << ',' << r.loop_jitter_s << ','
          << int(r.deadline_missed) << ',' << int(r.overrun) << '\n';
  timing_.flush();

  next_.onStep(r);
}

}  // namespace stylet
