#include "simulation/closed_loop_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "realtime/monotonic_clock.hpp"

namespace stylet {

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

ActuationLimits actuationLimits(const SafetyLimits& limits) {
  return {limits.max_tension_N, limits.max_tension_rate_N_per_s, limits.min_insertion_speed_mm_per_s,
          limits.max_insertion_speed_mm_per_s};
}

ClosedLoopOutcome runClosedLoop(PlantDriver& plant, TipController& controller,
                                const ReferenceTrajectory& reference, TipSensor& sensor,
                                const SafetyLimiter& limiter, const ClosedLoopSettings& settings,
                                StepObserver& observer) {
  SafePlant safe(plant, limiter.limits(), settings.event);
  return runClosedLoop(safe, controller, reference, sensor, settings, observer);
}

ClosedLoopOutcome runClosedLoop(SafePlant& plant, TipController& controller,
                                const ReferenceTrajectory& reference, TipSensor& sensor,
                                const ClosedLoopSettings& settings, StepObserver& observer) {
  plant.guardOrgans(settings.anatomy);
  const auto& event = settings.event;
  const auto finish = [&](int steps, bool stopped, std::string reason) {
    if (stopped && event) event("stopping: " + reason);
    const std::string problems = plant.shutDown();
    if (!problems.empty()) {
      reason += (reason.empty() ? "" : "; ") + problems;
      stopped = true;
    }
    return ClosedLoopOutcome{steps, stopped, std::move(reason), problems.empty()};
  };
  const ControllerTiming timing = controller.timing();
  if (auto problem = timingProblem(timing, settings.sample_time_s)) return finish(0, true, *problem);
  const double ts = settings.sample_time_s;
  const double preview_step_s = previewStepS(timing, ts);
  Eigen::Matrix3Xd preview(3, timing.preview_length);
  PlantShape shape;
  std::optional<Measurement> last_valid;
  double last_valid_time_s = 0.0, last_valid_latency_s = 0.0;
  try {
    plant.start();
    controller.setLimits(actuationLimits(plant.limits()));
    if (settings.anatomy && !settings.anatomy->empty()) {
      const std::optional<std::string> declined = controller.setObstacles(settings.anatomy);
      if (event)
        event(declined
                  ? "organs at risk: " + *declined + "; the host's clearance guard alone keeps the margins"
                  : "organs at risk: the controller keeps its distance from " +
                        std::to_string(settings.anatomy->organs().size()) + " organ(s)");
    }
    controller.reset();
    sensor.reset();
  } catch (const std::exception& e) {
    return finish(0, true, std::string("start failed: ") + e.what());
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
  const double deadline_s = plant.limits().controller_deadline_s;
  const int max_overruns = plant.limits().max_consecutive_overruns;
  std::optional<Command> previous_command;
  int overruns_in_a_row = 0;
  // Paced runs measure their jitter against the schedule origin + k Ts: the loop's start when the host paces
  // itself; when the device paces the loop, the earliest start seen so far (each step's start less k Ts), so
  // jitter is how much later than the best case a step began, not an offset from one lucky first sample.
  const bool hardware_paced = !settings.wall_clock_pacing && plant.capabilities().hardware;
  const bool paced = settings.wall_clock_pacing || hardware_paced;
  const double t0 = monotonicSeconds();
  double origin_s = 0.0, first_plant_time_s = 0.0;
  for (int k = 0; k <= settings.steps; ++k) {
    if (settings.stop_request) {
      if (auto reason = settings.stop_request()) {
        ClosedLoopOutcome outcome = finish(k, true, *reason);
        outcome.interrupted = true;
        return outcome;
      }
    }
    if (settings.wall_clock_pacing) sleepUntilSeconds(t0 + k * ts);
    StepRecord record;
    record.step = k;
    record.wall_time_s = monotonicSeconds() - t0;
    // A device-paced step begins when its reading is in: the first read may wait for the device's next state
    // (the later ones waited in advance), and counted from before it the origin would be early by that wait.
    double begun_s = record.wall_time_s;
    try {
      record.truth = plant.read();
      if (hardware_paced) begun_s = monotonicSeconds() - t0;
      if (sensor.needsShape()) plant.driver().readShape(shape);
    } catch (const std::exception& e) {
      return finish(k, true, std::string("plant measurement failed: ") + e.what());
    }
    if (hardware_paced) origin_s = k == 0 ? begun_s : std::min(origin_s, begun_s - k * ts);
    if (paced && k > 0) record.loop_jitter_s = begun_s - (origin_s + k * ts);
    if (auto problem = plant.checkMeasurement(record.truth)) {
      notify(record);
      return finish(k, true, *problem);
    }
    // The reference is sampled at the measurement's time on the run's clock (the plant's clock from its first
    // reading): a device's STATE a slot off the grid (a host that woke late takes the newest one) is compared
    // with where the target was at that moment, or the controller would see a moving target 5 ms behind the
    // tip and slow down. On the grid, as simulators always are, that is k Ts exactly.
    if (k == 0) first_plant_time_s = record.truth.time_s;
    const double measured_run_s = record.truth.time_s - first_plant_time_s;
    const double t_k = std::abs(measured_run_s - k * ts) < 1e-9 ? k * ts : measured_run_s;
    record.reference_mm = reference.positionAt(t_k);
    // The plant's tip against the target of when it was acquired: a bench tracker's tip is 33-66 ms old, and
    // against the target of now it would trail a moving one by that age (1 mm at 20 mm/s) whatever the
    // controller did. A simulator's tip has no age.
    record.error_mm =
        (record.truth.tip_position_mm -
         (record.truth.tip_age_s > 0.0 ? reference.positionAt(std::max(0.0, t_k - record.truth.tip_age_s))
                                       : record.reference_mm))
            .norm();
    SensorReading reading;
    try {
      reading = sensor.observe(record.truth, shape, record.truth.time_s);
    } catch (const std::exception& e) {
      return finish(k, true, std::string("the sensor failed: ") + e.what());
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
      return finish(k, true, std::string("the sensor has no valid reading yet (") + reading.status + ")");
    record.measured = *last_valid;
    record.sensor_latency_s = last_valid_latency_s + (record.truth.time_s - last_valid_time_s);
    const double lost_s = record.truth.time_s - last_valid_time_s;
    if (!reading.valid && lost_s > settings.max_sensor_loss_s) {
      notify(record);
      std::ostringstream why;
      why << "the sensor has had no valid reading for " << lost_s << " s (" << reading.status
          << "), more than sensor.max_lost_s = " << settings.max_sensor_loss_s << " s";
      return finish(k, true, why.str());
    }
    if (k == settings.steps) {
      record.final_row = true;
      if (auto problem = notify(record)) return finish(k, true, *problem);
      break;
    }
    reference.sample(t_k, preview_step_s, preview);
    Command command;
    const auto solve_start = std::chrono::steady_clock::now();
    try {
      command = controller.update(record.measured, preview, record.report);
    } catch (const std::exception& e) {
      notify(record);
      return finish(k, true, std::string("controller failed: ") + e.what());
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
    record.solve_time_us = wall_s * 1e6;
    if (auto problem = plant.checkCommand(command)) {
      notify(record);
      return finish(k, true, *problem);
    }
    // A late controller: its command answers an old measurement, so the previous one is held for this period;
    // too many in a row and the run stops. Only where time is real: an unpaced simulation waits for its
    // controller, so its results depend on the scenario alone, not on the machine's load (a slow update is
    // counted, not acted on).
    record.slow_solve = !paced && deadline_s > 0.0 && wall_s > deadline_s;
    if (paced && deadline_s > 0.0 && wall_s > deadline_s) {
      ++overruns_in_a_row;
      record.overrun = true;
      std::ostringstream what;
      what << "controller missed its deadline at step " << k << ": " << wall_s * 1e3 << " ms > "
           << deadline_s * 1e3 << " ms (" << overruns_in_a_row << " in a row)";
      if (event)
        event(what.str() + (overruns_in_a_row > max_overruns ? "" : "; the previous command is held"));
      if (overruns_in_a_row > max_overruns) {
        notify(record);
        return finish(
            k, true,
            what.str() + ", more than safety.max_consecutive_overruns = " + std::to_string(max_overruns));
      }
      command = previous_command.value_or(Command::stop());
    } else {
      overruns_in_a_row = 0;
    }
    const LimitedCommand limited = record.overrun ? LimitedCommand{command, false} : plant.limit(command, ts);
    if (auto problem = plant.organRefusal(record.truth, limited.command, ts)) {
      notify(record);
      return finish(k, true, *problem);
    }
    record.command = plant.stamp(limited.command, record.truth.time_s, ts);
    record.clamped = limited.clamped;
    record.deadline_missed = paced && monotonicSeconds() - t0 > origin_s + (k + 1) * ts;
    if (auto problem = notify(record)) return finish(k, true, *problem);
    try {
      controller.commandSent(record.command);
    } catch (const std::exception& e) {
      return finish(k, true, std::string("controller failed: ") + e.what());
    }
    try {
      plant.send(record.command);
      previous_command = record.command;
      plant.advance(ts);
    } catch (const std::exception& e) {
      return finish(k, true, std::string("plant failed: ") + e.what());
    }
    sensor.commandApplied(record.command, record.truth.time_s);
  }
  return finish(settings.steps, false, {});
}

}  // namespace stylet
