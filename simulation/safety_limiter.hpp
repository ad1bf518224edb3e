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
  /// With organs at risk: refuse a command that would carry the tip across a margin (ClearanceGuard).
  bool stop_before_organ_margin = true;

  /// The scenario's `safety` keys, a line a member; defaults are the initialisers above
  /// (apps/scenario/settings_keys.hpp).
  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = SafetyLimits;
    k.number("max_tension_N", &S::max_tension_N, "N", "Host clamp on every commanded tension.").above(0);
    k.number("max_insertion_speed_mm_per_s", &S::max_insertion_speed_mm_per_s, "mm/s", "Host clamp on u_s.");
    k.number("min_insertion_speed_mm_per_s", &S::min_insertion_speed_mm_per_s, "mm/s", "Host clamp on u_s.");
    k.number("max_depth_mm", &S::max_depth_mm, "mm",
             "The run stops safely when the tip z or stage travel exceeds this.")
        .above(0);
    k.number("max_insertion_force_N", &S::max_insertion_force_N, "N",
             "The run stops safely when the plant's measured insertion force exceeds this (plants that "
             "measure it, e.g. multibody).")
        .above(0);
    k.number(
         "controller_deadline_s", &S::controller_deadline_s, "s",
         "Wall time allowed per controller update, in a run paced by the wall clock or by a device (a late "
         "command is held, see max_consecutive_overruns); defaults to sample_time_s; 0 = none. An unpaced "
         "simulated run is not held to it (its results would depend on the machine's load): the updates "
         "past it are counted in summary.json realtime.slow_solves.")
        .atLeast(0)
        .derivedDefault();
    k.number(
         "max_solver_failure_fraction", &S::max_solver_failure_fraction, "",
         "A run in which the controller reports no converged solution on more than this share of its steps "
         "ends as failed (exit 1), even though each command was usable.")
        .within(0, 1);
    k.number("max_tension_rate_N_per_s", &S::max_tension_rate_N_per_s, "N/s",
             "Host limit on how fast a commanded tension may change from one command to the next.")
        .above(0);
    k.vector3("workspace_min_mm", &S::workspace_min_mm, "mm",
              "Lower corner of the box the tip must stay in; outside it the run stops safely.");
    k.vector3("workspace_max_mm", &S::workspace_max_mm, "mm", "Upper corner of the tip's workspace box.");
    k.number("tension_tolerance_N", &S::tension_tolerance_N, "N",
             "Measured and commanded tensions (plants that measure them) may differ by this much...")
        .above(0);
    k.number(
         "tension_disagreement_s", &S::tension_disagreement_s, "s",
         "...for at most this long; longer (a stuck load cell, an overshooting tension loop) stops the run "
         "safely.")
        .atLeast(0);
    k.integer(
         "max_consecutive_overruns", &S::max_consecutive_overruns, "",
         "A controller update past safety.controller_deadline_s holds the previous command for one period; "
         "more than this many in a row stop the run safely.")
        .atLeast(1);
    k.number(
         "command_lifetime_periods", &S::command_lifetime_periods, "",
         "Each command is valid this many loop periods past the measurement it answers; a driver (and the "
         "bench's firmware) stops on its own when no newer one came by then.")
        .within(1, 100);
    k.boolean("stop_before_organ_margin", &S::stop_before_organ_margin,
              "With organs at risk (anatomy): stop the run safely before a command carries the tip across an "
              "organ's margin within the period. false only to study a controller that crosses (the crossing "
              "then fails the run).");
  }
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
