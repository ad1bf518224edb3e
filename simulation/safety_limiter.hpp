#pragma once
/// @file
/// Limits the host enforces between the controller and the plant, whatever the controller plugin does.
/// Tension and speed are clamped; a non-finite command or measurement, a stale measurement, a missed
/// deadline, too deep an insertion or too large an insertion force ends the run with a safe stop.

#include <optional>
#include <string>

#include "simulation/run_types.hpp"

namespace stylet {

struct SafetyLimits {
  double max_tension_N = 7.0;
  double max_insertion_speed_mm_per_s = 25.0;
  double min_insertion_speed_mm_per_s = -5.0;
  double max_depth_mm = 300.0;          ///< tip z and stage travel
  double controller_deadline_s = 0.0;   ///< wall time allowed per controller update; 0 = none
  double max_insertion_force_N = 20.0;  ///< measured axial force, for plants that measure it
  /// Share of steps without a converged controller solution above which the host calls a run failed.
  double max_solver_failure_fraction = 0.1;
};

struct LimitedCommand {
  Command command;
  bool clamped = false;
};

class SafetyLimiter final {
 public:
  /// Throws std::invalid_argument on inconsistent limits.
  explicit SafetyLimiter(const SafetyLimits& limits);
  const SafetyLimits& limits() const { return limits_; }

  /// A reason to stop, if the measurement cannot be trusted. previous_time_s < 0 means no previous one.
  std::optional<std::string> checkMeasurement(const Measurement& measurement, double previous_time_s) const;
  /// A reason to stop, if the command is unusable (non-finite) or came too late.
  std::optional<std::string> checkCommand(const Command& command, double update_wall_time_s) const;
  /// Clamps speed and tensions into the limits.
  LimitedCommand limit(const Command& command) const;

 private:
  SafetyLimits limits_;
};

}  // namespace stylet
