#include "simulation/safety_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stylet {

SafetySupervisor::SafetySupervisor(const SafetyLimits& limits) : limiter_(limits) {}

std::string SafetySupervisor::tighten(const DeviceLimits& device) {
  SafetyLimits l = limiter_.limits();
  std::ostringstream changed;
  const auto lower = [&](double& host, double given, const char* name) {
    if (std::isfinite(given) && given < host) {
      changed << (changed.tellp() > 0 ? ", " : "") << name << " " << host << " -> " << given;
      host = given;
    }
  };
  lower(l.max_tension_N, device.max_tension_N, "max_tension_N");
  lower(l.max_insertion_speed_mm_per_s, device.max_insertion_speed_mm_per_s, "max_insertion_speed_mm_per_s");
  lower(l.max_depth_mm, device.max_depth_mm, "max_depth_mm");
  if (device.max_tension_rate_N_per_s > 0.0)
    lower(l.max_tension_rate_N_per_s, device.max_tension_rate_N_per_s, "max_tension_rate_N_per_s");
  if (std::isfinite(device.min_insertion_speed_mm_per_s) &&
      device.min_insertion_speed_mm_per_s > l.min_insertion_speed_mm_per_s) {
    changed << (changed.tellp() > 0 ? ", " : "") << "min_insertion_speed_mm_per_s "
            << l.min_insertion_speed_mm_per_s << " -> " << device.min_insertion_speed_mm_per_s;
    l.min_insertion_speed_mm_per_s = device.min_insertion_speed_mm_per_s;
  }
  limiter_ = SafetyLimiter(l);
  return changed.str();
}

std::optional<std::string> SafetySupervisor::checkMeasurement(const Measurement& m) {
  if (auto problem = limiter_.checkMeasurement(m, previous_time_s_)) return problem;
  if (m.sequence != 0 && previous_sequence_ != 0 && m.sequence <= previous_sequence_)
    return "non-monotonic measurement: sequence " + std::to_string(m.sequence) + " after " +
           std::to_string(previous_sequence_);
  previous_time_s_ = m.time_s;
  previous_sequence_ = m.sequence;
  const SafetyLimits& l = limiter_.limits();
  const Eigen::Vector3d& p = m.tip_position_mm;
  if ((p.array() < l.workspace_min_mm.array()).any() || (p.array() > l.workspace_max_mm.array()).any()) {
    std::ostringstream why;
    why << "tip at [" << p.x() << ", " << p.y() << ", " << p.z() << "] mm left the workspace box ["
        << l.workspace_min_mm.transpose() << "] .. [" << l.workspace_max_mm.transpose() << "] mm";
    return why.str();
  }
  if (m.has_tendon_tensions && last_sent_) {
    const double gap = (m.tendon_tensions_N - last_sent_->tendon_tensions_N).cwiseAbs().maxCoeff();
    if (gap <= l.tension_tolerance_N) {
      disagreeing_since_s_.reset();
    } else {
      if (!disagreeing_since_s_) disagreeing_since_s_ = m.time_s;
      // Within a nanosecond: device times in microseconds, converted, differ by 0.24999999999999997 s where
      // the clock says 0.25, and the stop would wait a period longer.
      if (m.time_s - *disagreeing_since_s_ >= l.tension_disagreement_s - 1e-9) {
        std::ostringstream why;
        why << "measured tensions [" << m.tendon_tensions_N.transpose() << "] N disagree with the commanded ["
            << last_sent_->tendon_tensions_N.transpose() << "] N by " << gap << " N (more than "
            << l.tension_tolerance_N << " N) for " << m.time_s - *disagreeing_since_s_ << " s";
        return why.str();
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> SafetySupervisor::checkCommand(const Command& command) const {
  return limiter_.checkCommand(command, 0.0);
}

LimitedCommand SafetySupervisor::limit(const Command& command, double dt_s) const {
  LimitedCommand out = limiter_.limit(command);
  const double rate = limiter_.limits().max_tension_rate_N_per_s;
  if (last_sent_ && std::isfinite(rate)) {
    const double step = rate * dt_s;
    const Eigen::Vector3d& before = last_sent_->tendon_tensions_N;
    const Eigen::Vector3d low = (before.array() - step).matrix(), high = (before.array() + step).matrix();
    const Eigen::Vector3d limited = out.command.tendon_tensions_N.cwiseMax(low).cwiseMin(high);
    out.clamped = out.clamped || limited != out.command.tendon_tensions_N;
    out.command.tendon_tensions_N = limited;
  }
  return out;
}

}  // namespace stylet
