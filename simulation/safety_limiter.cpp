#include "simulation/safety_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stylet {

SafetyLimiter::SafetyLimiter(const SafetyLimits& limits) : limits_(limits) {
  if (!(limits_.max_tension_N > 0.0) ||
      !(limits_.min_insertion_speed_mm_per_s < limits_.max_insertion_speed_mm_per_s) ||
      !(limits_.max_depth_mm > 0.0) || !(limits_.controller_deadline_s >= 0.0) ||
      !(limits_.max_insertion_force_N > 0.0) || !(limits_.max_tension_rate_N_per_s > 0.0) ||
      !(limits_.workspace_min_mm.array() < limits_.workspace_max_mm.array()).all() ||
      !(limits_.tension_tolerance_N > 0.0) || !(limits_.tension_disagreement_s >= 0.0) ||
      limits_.max_consecutive_overruns < 1) {
    throw std::invalid_argument(
        "safety limits: need max tension > 0, min speed < max speed, depth > 0, deadline >= 0, force > 0, "
        "tension rate > 0, workspace min < max, tension tolerance > 0, disagreement time >= 0, overruns >= "
        "1");
  }
}

std::optional<std::string> SafetyLimiter::checkMeasurement(const Measurement& m,
                                                           double previous_time_s) const {
  if (!std::isfinite(m.time_s) || !m.tip_position_mm.allFinite() || !m.tip_direction.allFinite() ||
      !std::isfinite(m.stage_position_mm) || (m.has_tendon_tensions && !m.tendon_tensions_N.allFinite()) ||
      (m.has_insertion_force && !std::isfinite(m.insertion_force_N))) {
    return "plant returned a non-finite measurement";
  }
  if (previous_time_s >= 0.0 && !(m.time_s > previous_time_s)) {
    return "stale measurement: plant clock did not advance (" + std::to_string(m.time_s) + " s)";
  }
  if (m.tip_position_mm.z() > limits_.max_depth_mm || m.stage_position_mm > limits_.max_depth_mm) {
    return "insertion depth limit " + std::to_string(limits_.max_depth_mm) + " mm exceeded";
  }
  if (m.has_insertion_force && std::abs(m.insertion_force_N) > limits_.max_insertion_force_N) {
    return "insertion force " + std::to_string(m.insertion_force_N) + " N exceeds the limit " +
           std::to_string(limits_.max_insertion_force_N) + " N";
  }
  return std::nullopt;
}

std::optional<std::string> SafetyLimiter::checkCommand(const Command& command,
                                                       double update_wall_time_s) const {
  if (!command.virtual_input.allFinite() || !command.tendon_tensions_N.allFinite()) {
    return "controller returned a non-finite command";
  }
  if (limits_.controller_deadline_s > 0.0 && update_wall_time_s > limits_.controller_deadline_s) {
    return "controller missed its deadline: " + std::to_string(update_wall_time_s * 1e3) + " ms > " +
           std::to_string(limits_.controller_deadline_s * 1e3) + " ms";
  }
  return std::nullopt;
}

LimitedCommand SafetyLimiter::limit(const Command& command) const {
  LimitedCommand out{command, false};
  double& speed = out.command.virtual_input(0);
  const double clamped_speed =
      std::clamp(speed, limits_.min_insertion_speed_mm_per_s, limits_.max_insertion_speed_mm_per_s);
  const Eigen::Vector3d clamped_tensions =
      command.tendon_tensions_N.cwiseMax(0.0).cwiseMin(limits_.max_tension_N);
  out.clamped = clamped_speed != speed || clamped_tensions != command.tendon_tensions_N;
  speed = clamped_speed;
  out.command.tendon_tensions_N = clamped_tensions;
  return out;
}

}  // namespace stylet
