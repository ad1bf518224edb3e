#include "simulation/open_loop_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stylet {

OpenLoopProfile::OpenLoopProfile(std::vector<OpenLoopSample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("the profile has no rows");
  if (samples_.front().time_s != 0.0) throw std::invalid_argument("the first row must be at time 0 s");
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const OpenLoopSample& row = samples_[i];
    const std::string where = "row " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(row.time_s) || !std::isfinite(row.insertion_speed_mm_per_s) ||
        !row.tensions_N.allFinite())
      throw std::invalid_argument(where + "values must be finite");
    if ((row.tensions_N.array() < 0).any()) throw std::invalid_argument(where + "tensions must be >= 0 N");
    if (i > 0 && !(row.time_s > samples_[i - 1].time_s))
      throw std::invalid_argument(where + "times must increase");
  }
}

Command OpenLoopProfile::commandAt(double time_s) const {
  // The last row whose time has come; a tiny tolerance so that sampling at exactly a row's time picks it.
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), time_s + 1e-9,
                                      [](double t, const OpenLoopSample& row) { return t < row.time_s; });
  const OpenLoopSample& row = after == samples_.begin() ? samples_.front() : *(after - 1);
  Command command;
  command.virtual_input << row.insertion_speed_mm_per_s, 0.0, 0.0;
  command.tendon_tensions_N = row.tensions_N;
  return command;
}

Command OpenLoopController::update(const Measurement&, const Eigen::Matrix3Xd&, ControllerReport& report) {
  report = {};
  report.status_name = "open_loop";
  return profile_.commandAt(static_cast<double>(updates_++) * sample_time_s_);
}

}  // namespace stylet
