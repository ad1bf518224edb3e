#include "simulation/closed_loop_run.hpp"

#include <chrono>

namespace stylet {
namespace {

ClosedLoopOutcome safeStop(PlantDriver& plant, int steps, std::string reason) {
  plant.release();
  return {steps, true, std::move(reason)};
}

}  // namespace

ClosedLoopOutcome runClosedLoop(PlantDriver& plant, TipController& controller,
                                const ReferenceTrajectory& reference, SensorModel& sensor,
                                const SafetyLimiter& limiter, const ClosedLoopSettings& settings,
                                StepObserver& observer) {
  Eigen::Matrix3Xd preview(3, controller.previewLength());
  double previous_time_s = -1.0;
  try {
    plant.reset();
    controller.reset();
    sensor.reset();
  } catch (const std::exception& e) {
    return safeStop(plant, 0, std::string("reset failed: ") + e.what());
  }
  for (int k = 0; k <= settings.steps; ++k) {
    StepRecord record;
    record.step = k;
    try {
      record.truth = plant.readMeasurement();
    } catch (const std::exception& e) {
      return safeStop(plant, k, std::string("plant measurement failed: ") + e.what());
    }
    if (auto problem = limiter.checkMeasurement(record.truth, previous_time_s))
      return safeStop(plant, k, *problem);
    previous_time_s = record.truth.time_s;
    // The reference is indexed by step, so the plant's clock jitter (hardware) does not shift it.
    const double t_k = k * settings.sample_time_s;
    record.reference_mm = reference.positionAt(t_k);
    record.error_mm = (record.truth.tip_position_mm - record.reference_mm).norm();
    record.measured = sensor.observe(record.truth);
    if (k == settings.steps) {
      record.final_row = true;
      observer.onStep(record);
      break;
    }
    reference.sample(t_k, settings.sample_time_s, preview);
    Command command;
    const auto start = std::chrono::steady_clock::now();
    try {
      command = controller.update(record.measured, preview, record.report);
    } catch (const std::exception& e) {
      observer.onStep(record);
      return safeStop(plant, k, std::string("controller failed: ") + e.what());
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record.solve_time_us = wall_s * 1e6;
    if (auto problem = limiter.checkCommand(command, wall_s)) {
      observer.onStep(record);
      return safeStop(plant, k, *problem);
    }
    const LimitedCommand limited = limiter.limit(command);
    record.command = limited.command;
    record.clamped = limited.clamped;
    observer.onStep(record);
    try {
      plant.writeCommand(record.command);
      plant.advance(settings.sample_time_s);
    } catch (const std::exception& e) {
      return safeStop(plant, k, std::string("plant failed: ") + e.what());
    }
  }
  plant.release();
  return {settings.steps, false, {}};
}

}  // namespace stylet
