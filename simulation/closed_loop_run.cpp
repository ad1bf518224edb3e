#include "simulation/closed_loop_run.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace stylet {
namespace {

// Tries each step of leaving the run; every failure is kept, since a plant that cannot reach its safe state
// must be reported, never ignored.
std::string shutDown(PlantDriver& plant) {
  std::string problems;
  const auto attempt = [&](const char* what, auto&& call) {
    try {
      call();
    } catch (const std::exception& e) {
      problems += std::string(problems.empty() ? "" : "; ") + what + " failed: " + e.what();
    }
  };
  attempt("release", [&] { plant.release(); });
  attempt("deactivate", [&] { plant.deactivate(); });
  attempt("cleanup", [&] { plant.cleanup(); });
  return problems;
}

ClosedLoopOutcome finish(PlantDriver& plant, int steps, bool stopped, std::string reason) {
  const std::string problems = shutDown(plant);
  if (!problems.empty()) {
    reason += (reason.empty() ? "" : "; ") + problems;
    stopped = true;
  }
  return {steps, stopped, std::move(reason), problems.empty()};
}

}  // namespace

std::optional<std::string> timingProblem(const ControllerTiming& timing, double loop_period_s) {
  std::ostringstream why;
  if (timing.preview_length < 1) return "the controller asks for no reference points";
  const double step = timing.prediction_step_s;
  if (step == 0.0) return std::nullopt;
  if (!std::isfinite(step) || step < 0.0) {
    why << "the controller declares a prediction step of " << step << " s";
    return why.str();
  }
  const double ratio = step / loop_period_s;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
    why << "the controller predicts in steps of " << step << " s but is called every " << loop_period_s
        << " s (sample_time_s): its prediction step must be a whole multiple of the loop period";
    return why.str();
  }
  return std::nullopt;
}

double previewStepS(const ControllerTiming& timing, double loop_period_s) {
  return timing.prediction_step_s > 0.0 ? timing.prediction_step_s : loop_period_s;
}

ClosedLoopOutcome runClosedLoop(PlantDriver& plant, TipController& controller,
                                const ReferenceTrajectory& reference, TipSensor& sensor,
                                const SafetyLimiter& limiter, const ClosedLoopSettings& settings,
                                StepObserver& observer) {
  const ControllerTiming timing = controller.timing();
  if (auto problem = timingProblem(timing, settings.sample_time_s)) return finish(plant, 0, true, *problem);
  const double preview_step_s = previewStepS(timing, settings.sample_time_s);
  Eigen::Matrix3Xd preview(3, timing.preview_length);
  PlantShape shape;
  std::optional<Measurement> last_valid;
  double last_valid_time_s = 0.0, last_valid_latency_s = 0.0;
  double previous_time_s = -1.0;
  try {
    startPlant(plant);
    controller.reset();
    sensor.reset();
  } catch (const std::exception& e) {
    return finish(plant, 0, true, std::string("start failed: ") + e.what());
  }
  // An observer that cannot record a step (a full disk) ends the run: results nobody can read are no results.
  const auto notify = [&](const StepRecord& record) -> std::optional<std::string> {
    try {
      observer.onStep(record);
      return std::nullopt;
    } catch (const std::exception& e) {
      return std::string("recording step ") + std::to_string(record.step) + " failed: " + e.what();
    }
  };
  for (int k = 0; k <= settings.steps; ++k) {
    if (settings.stop_request) {
      if (auto reason = settings.stop_request()) {
        ClosedLoopOutcome outcome = finish(plant, k, true, *reason);
        outcome.interrupted = true;
        return outcome;
      }
    }
    StepRecord record;
    record.step = k;
    try {
      record.truth = plant.readMeasurement();
      if (sensor.needsShape()) plant.readShape(shape);
    } catch (const std::exception& e) {
      return finish(plant, k, true, std::string("plant measurement failed: ") + e.what());
    }
    if (auto problem = limiter.checkMeasurement(record.truth, previous_time_s))
      return finish(plant, k, true, *problem);
    previous_time_s = record.truth.time_s;
    // The reference is indexed by step, so the plant's clock jitter (hardware) does not shift it.
    const double t_k = k * settings.sample_time_s;
    record.reference_mm = reference.positionAt(t_k);
    record.error_mm = (record.truth.tip_position_mm - record.reference_mm).norm();
    SensorReading reading;
    try {
      reading = sensor.observe(record.truth, shape, record.truth.time_s);
    } catch (const std::exception& e) {
      return finish(plant, k, true, std::string("the sensor failed: ") + e.what());
    }
    record.sensor_valid = reading.valid;
    record.sensor_status = reading.status;
    record.sensor_fresh = reading.fresh;
    if (reading.valid) record.sensor_truth_mm = reading.acquired_truth_mm;
    if (reading.valid) {
      last_valid = reading.measurement;
      last_valid_time_s = record.truth.time_s;
      last_valid_latency_s = reading.latency_s;
    }
    if (!last_valid)
      return finish(plant, k, true,
                    std::string("the sensor has no valid reading yet (") + reading.status + ")");
    record.measured = *last_valid;
    record.sensor_latency_s = last_valid_latency_s + (record.truth.time_s - last_valid_time_s);
    const double lost_s = record.truth.time_s - last_valid_time_s;
    if (!reading.valid && lost_s > settings.max_sensor_loss_s) {
      notify(record);
      std::ostringstream why;
      why << "the sensor has had no valid reading for " << lost_s << " s (" << reading.status
          << "), more than sensor.max_lost_s = " << settings.max_sensor_loss_s << " s";
      return finish(plant, k, true, why.str());
    }
    if (k == settings.steps) {
      record.final_row = true;
      if (auto problem = notify(record)) return finish(plant, k, true, *problem);
      break;
    }
    reference.sample(t_k, preview_step_s, preview);
    Command command;
    const auto start = std::chrono::steady_clock::now();
    try {
      command = controller.update(record.measured, preview, record.report);
    } catch (const std::exception& e) {
      notify(record);
      return finish(plant, k, true, std::string("controller failed: ") + e.what());
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record.solve_time_us = wall_s * 1e6;
    if (auto problem = limiter.checkCommand(command, wall_s)) {
      notify(record);
      return finish(plant, k, true, *problem);
    }
    const LimitedCommand limited = limiter.limit(command);
    record.command = limited.command;
    record.command.sequence = static_cast<std::uint64_t>(k) + 1;
    record.command.valid_until_s = record.truth.time_s + kCommandLifetimePeriods * settings.sample_time_s;
    record.clamped = limited.clamped;
    if (auto problem = notify(record)) return finish(plant, k, true, *problem);
    try {
      plant.writeCommand(record.command);
      plant.advance(settings.sample_time_s);
    } catch (const std::exception& e) {
      return finish(plant, k, true, std::string("plant failed: ") + e.what());
    }
  }
  return finish(plant, settings.steps, false, {});
}

}  // namespace stylet
