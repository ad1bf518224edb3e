#pragma once
/// @file
/// The host's run loop: measure, sense, control, limit, command, advance; one loop period per step.
/// It never asks which plant, controller or sensor it has. It takes the plant through its lifecycle
/// (configure, reset if the plant can reset itself, activate; deactivate and cleanup at the end) and never
/// resets hardware. Any failure ends the run with a safe stop (tensions released, insertion stopped) and a
/// reason; a failed release is part of the reason.

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "simulation/clearance_guard.hpp"
#include "simulation/plant_driver.hpp"
#include "simulation/reference_trajectory.hpp"
#include "simulation/safe_plant.hpp"
#include "simulation/safety_limiter.hpp"
#include "simulation/tip_controller.hpp"
#include "simulation/tip_sensor.hpp"

namespace stylet {

struct StepRecord {
  int step = 0;
  Measurement truth;         ///< what the plant reports
  Measurement measured;      ///< what the controller saw
  bool sensor_valid = true;  ///< false: the sensor had no reading; measured is the last valid one
  const char* sensor_status = "ideal";
  double sensor_latency_s = 0.0;                   ///< age of the tip the controller saw
  bool sensor_fresh = true;                        ///< a new reading this step
  std::optional<Eigen::Vector3d> sensor_truth_mm;  ///< the true tip when this step's reading was acquired
  Eigen::Vector3d reference_mm = Eigen::Vector3d::Zero();
  double error_mm = 0.0;  ///< |truth tip - reference|
  Command command;        ///< as sent to the plant, after the limiter
  ControllerReport report;
  double solve_time_us = 0.0;
  bool clamped = false;
  double wall_time_s = 0.0;      ///< host time since the loop started, when this step began
  double loop_jitter_s = 0.0;    ///< paced runs: how late this step began against t0 + k Ts
  bool deadline_missed = false;  ///< paced runs: the command went out after the next period had begun
  bool overrun = false;          ///< the controller was late: the previous command was held instead
  bool slow_solve = false;       ///< unpaced: the update took longer than the deadline (not enforced)
  bool final_row = false;        ///< the state after the last command; no command was computed
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void onStep(const StepRecord& record) = 0;
};

struct ClosedLoopSettings {
  double sample_time_s = 0.05;  ///< the loop period
  int steps = 210;
  /// Asked at every step boundary; a reason ends the run there as an interruption (e.g. Ctrl-C).
  std::function<std::optional<std::string>()> stop_request;
  /// A sensor without a valid reading for longer than this stops the run safely (a camera that lost the tip).
  double max_sensor_loss_s = std::numeric_limits<double>::infinity();
  /// The host sleeps until t0 + k Ts (absolute deadlines) before each step: a simulated plant in real time.
  bool wall_clock_pacing = false;
  /// Lifecycle transitions, the device's limits, overruns and the reason of a stop, as they happen.
  std::function<void(const std::string&)> event;
  /// Organs at risk: a command that would carry the tip across a margin stops the run first.
  std::shared_ptr<const AnatomyScene> anatomy;
};

/// Settings of a run of `steps` periods of sample_time_s, everything else at its default.
inline ClosedLoopSettings loopSettings(double sample_time_s, int steps) {
  ClosedLoopSettings settings;
  settings.sample_time_s = sample_time_s;
  settings.steps = steps;
  return settings;
}

struct ClosedLoopOutcome {
  int steps_completed = 0;
  bool stopped_early = false;
  std::string stop_reason;         ///< empty when the run completed
  bool safe_state_reached = true;  ///< false: release, deactivate or cleanup failed (said in stop_reason)
  bool interrupted = false;        ///< ended by stop_request
  /// How the run left the plant, for messages.
  const char* safeStateText() const {
    return safe_state_reached ? "tensions released, insertion stopped"
                              : "the plant may NOT be in its safe state";
  }
};

/// Why a controller planning with `timing` cannot be called every loop_period_s, if it cannot: its
/// prediction step must be a whole multiple of the loop period (the preview is sampled at that step).
std::optional<std::string> timingProblem(const ControllerTiming& timing, double loop_period_s);

/// The step the reference preview is sampled at.
double previewStepS(const ControllerTiming& timing, double loop_period_s);
/// What a controller is told the host enforces (TipController::setLimits).
ActuationLimits actuationLimits(const SafetyLimits& limits);

/// Runs the loop through the host's safety layer: the plant is started, limited and shut down by `plant`.
ClosedLoopOutcome runClosedLoop(SafePlant& plant, TipController& controller,
                                const ReferenceTrajectory& reference, TipSensor& sensor,
                                const ClosedLoopSettings& settings, StepObserver& observer);

/// The same, with a SafePlant made of the driver and the limiter's limits (events to settings.event).
ClosedLoopOutcome runClosedLoop(PlantDriver& plant, TipController& controller,
                                const ReferenceTrajectory& reference, TipSensor& sensor,
                                const SafetyLimiter& limiter, const ClosedLoopSettings& settings,
                                StepObserver& observer);

}  // namespace stylet
