#pragma once
/// @file
/// The host's run loop: measure, sense, control, limit, command, advance; one sample period per step.
/// It never asks which plant or controller it has. Any failure ends the run with a safe stop
/// (tensions released, insertion stopped) and a reason.

#include <string>

#include "simulation/plant_driver.hpp"
#include "simulation/reference_trajectory.hpp"
#include "simulation/safety_limiter.hpp"
#include "simulation/sensor_model.hpp"
#include "simulation/tip_controller.hpp"

namespace stylet {

struct StepRecord {
  int step = 0;
  Measurement truth;     ///< what the plant reports
  Measurement measured;  ///< what the controller saw
  Eigen::Vector3d reference_mm = Eigen::Vector3d::Zero();
  double error_mm = 0.0;  ///< |truth tip - reference|
  Command command;        ///< as sent to the plant, after the limiter
  ControllerReport report;
  double solve_time_us = 0.0;
  bool clamped = false;
  bool final_row = false;  ///< the state after the last command; no command was computed
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void onStep(const StepRecord& record) = 0;
};

struct ClosedLoopSettings {
  double sample_time_s = 0.05;
  int steps = 210;
};

struct ClosedLoopOutcome {
  int steps_completed = 0;
  bool stopped_early = false;
  std::string stop_reason;  ///< empty when the run completed
};

ClosedLoopOutcome runClosedLoop(PlantDriver& plant, TipController& controller,
                                const ReferenceTrajectory& reference, SensorModel& sensor,
                                const SafetyLimiter& limiter, const ClosedLoopSettings& settings,
                                StepObserver& observer);

}  // namespace stylet
