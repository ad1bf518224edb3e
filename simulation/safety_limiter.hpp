#pragma once
/// @file
/// Limits the host enforces between the controller and the plant, whatever the controller plugin does.
/// Tension and speed are clamped; a non-finite command or measurement, a stale measurement, a missed
/// deadline, too deep an insertion or too large an insertion force ends the run with a safe stop.

#include <Eigen/Core>
#include <limits>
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
  double max_tension_rate_N_per_s = std::numeric_limits<double>::infinity();  ///< change between commands
  Eigen::Vector3d workspace_min_mm{-150.0, -150.0, -50.0};  ///< the tip must stay inside this box
  Eigen::Vector3d workspace_max_mm{150.0, 150.0, 400.0};
  double tension_tolerance_N = 1.0;      ///< measured vs commanded tension, beyond it for
  double tension_disagreement_s = 0.25;  ///< this long: a safe stop
  int max_consecutive_overruns = 3;      ///< controller updates past the deadline in a row before a safe stop
  /// A command stays valid this many loop periods past the measurement it answers; the plant (the device)
  /// stops on its own when no newer one came by then.
  double command_lifetime_periods = 2.0;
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
