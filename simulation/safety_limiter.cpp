#include "simulation/safety_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stylet {

SafetyLimiter::SafetyLimiter(const SafetyLimits& limits) : limits_(limits) {
  const SafetyLimits& l = limits_;
  std::string problems;
  const auto need = [&](bool ok, const char* what) {
    if (!ok) problems += (problems.empty() ? "" : ", ") + std::string(what);
  };
  need(l.max_tension_N > 0.0, "max_tension_N > 0");
  need(l.min_insertion_speed_mm_per_s < l.max_insertion_speed_mm_per_s,
       "min_insertion_speed_mm_per_s < max_insertion_speed_mm_per_s");
  need(l.max_depth_mm > 0.0, "max_depth_mm > 0");
  need(l.controller_deadline_s >= 0.0, "controller_deadline_s >= 0");
  need(l.max_insertion_force_N > 0.0, "max_insertion_force_N > 0");
  need(l.max_tension_rate_N_per_s > 0.0, "max_tension_rate_N_per_s > 0");
  need((l.workspace_min_mm.array() < l.workspace_max_mm.array()).all(),
       "workspace_min_mm < workspace_max_mm on every axis");
  need(l.tension_tolerance_N > 0.0, "tension_tolerance_N > 0");
  need(l.tension_disagreement_s >= 0.0, "tension_disagreement_s >= 0");
  need(l.max_consecutive_overruns >= 1, "max_consecutive_overruns >= 1");
  need(l.command_lifetime_periods >= 1.0, "command_lifetime_periods >= 1");
  if (!problems.empty()) throw std::invalid_argument("safety limits: need " + problems);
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
