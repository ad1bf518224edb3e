// libFuzzer target: any bytes as a reference waypoint CSV (reference.type: csv) and as a calibration
// trajectories CSV (stylet calibrate --trajectories). Each reader returns or throws std::runtime_error naming
// the file and line; anything else is a bug.

#include <stdexcept>

#include "apps/calibrate/trajectory_csv.hpp"
#include "fuzz/fuzz_input_file.hpp"
#include "simulation/reference_trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = stylet::fuzz::writeInputFile(data, size, "input.csv");
  try {
    std::vector<double> times;
    std::vector<Eigen::Vector3d> points;
    stylet::readWaypointsCsv(file.string(), times, points);
    stylet::ReferenceSpec spec;
    spec.type = stylet::ReferenceType::waypoints_csv;
    spec.times_s = times;
    spec.points_mm = points;
    const stylet::ReferenceTrajectory reference(spec);
    (void)reference.positionAt(0.5 * times.back());
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  try {
    stylet::readPathsCsv(file.string());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
