#include "apps/run/scenario_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "apps/io/interruption.hpp"
#include "apps/io/sha256.hpp"
#include "apps/media/media_module.hpp"
#include "apps/run/organ_surfaces_file.hpp"
#include "apps/run/run_plots.hpp"
#include "apps/stylet_version.hpp"
#include "common/checked_output.hpp"
#include "plugins/plugin_loader.hpp"
#include "realtime/realtime_setup.hpp"
#include "render/shape_frames.hpp"
#include "sensing/ideal_tip_sensor.hpp"
#include "sensing/model_tip_estimator.hpp"

namespace stylet {
namespace {

// Forwards steps to the log and prints progress once the run has taken a second.
class ProgressObserver final : public StepObserver {
 public:
  ProgressObserver(StepObserver& inner, const std::string& name, int steps, bool enabled)
      : inner_(inner),
        name_(name),
        steps_(steps),
        enabled_(enabled),
        start_(std::chrono::steady_clock::now()) {}
  ~ProgressObserver() override {
    if (printed_) std::fprintf(stderr, "\n");
  }
  void onStep(const StepRecord& record) override {
    inner_.onStep(record);
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    printed_ = true;
    std::fprintf(stderr, "\r%s: step %d/%d (%.0f %%)", name_.c_str(), record.step, steps_,
                 100.0 * record.step / steps_);
  }

 private:
  StepObserver& inner_;
  std::string name_;
  int steps_;
  bool enabled_, printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// Writes the plant's shape as the run goes: the centerline every few steps (up to a bound on the points, then
// only the final shape) and the articulated twist every step, when the plant knows them.
class ShapeTrace final : public StepObserver {
 public:
  ShapeTrace(StepObserver& inner, PlantDriver& plant, const std::filesystem::path& dir, int every_steps,
             long max_points)
      : inner_(inner), plant_(plant), every_steps_(every_steps), points_left_(max_points) {
    if (!plant_.readShape(shape_) || shape_.centerline_mm.empty()) return;
    centerline_ = std::make_unique<CheckedFile>(dir / "centerline.csv");
    *centerline_ << "step,time_s,index,x_mm,y_mm,z_mm\n";
    centerline_->stream().precision(10);
    if (!plant_.articulatedTwist().empty()) {
      twist_ = std::make_unique<CheckedFile>(dir / "twist.csv");
      *twist_ << "step,time_s,link,twist_rad\n";
      twist_->stream().precision(10);
    }
  }
  void onStep(const StepRecord& record) override {
    inner_.onStep(record);
    const double t = record.truth.time_s;
    const bool due = record.final_row || (every_steps_ > 0 && record.step % every_steps_ == 0);
    if (centerline_ && due) {
      plant_.readShape(shape_);
      const auto& points = shape_.centerline_mm;
      if (record.final_row || static_cast<long>(points.size()) <= points_left_) {
        points_left_ -= static_cast<long>(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
          *centerline_ << record.step << ',' << t << ',' << i << ',' << points[i].x() << ',' << points[i].y()
                       << ',' << points[i].z() << '\n';
        centerline_->flush();
      } else {
        truncated_ = true;
      }
    }
    if (twist_) {
      const auto twist = plant_.articulatedTwist();
      for (std::size_t i = 0; i < twist.size(); ++i)
        *twist_ << record.step << ',' << t << ',' << i << ',' << twist[i] << '\n';
      twist_->flush();
      if (!twist.empty()) final_tip_twist_rad_ = twist.back();
    }
  }
  void close() {
    if (centerline_) centerline_->close();
    if (twist_) twist_->close();
  }
  bool hasTwist() const { return twist_ != nullptr; }
  bool truncated() const { return truncated_; }
  double finalTipTwist() const { return final_tip_twist_rad_; }

 private:
  StepObserver& inner_;
  PlantDriver& plant_;
  int every_steps_;
  long points_left_;
  bool truncated_ = false;
  PlantShape shape_;
  std::unique_ptr<CheckedFile> centerline_, twist_;
  double final_tip_twist_rad_ = 0.0;
};

// Writes the plant's whole shape every step into shapes.csv, for `stylet video`.
class ShapeFramesTrace final : public StepObserver {
 public:
  ShapeFramesTrace(StepObserver& inner, PlantDriver& plant, const std::filesystem::path& dir, bool enabled)
      : inner_(inner), plant_(plant) {
    if (enabled) writer_ = std::make_unique<ShapeFramesWriter>(dir / "shapes.csv");
  }
  void onStep(const StepRecord& record) override {
    inner_.onStep(record);
    if (!writer_ || !plant_.readShape(shape_)) return;
    writer_->write(record.step, record.truth.time_s, shape_);
  }
  void close() {
    if (writer_) writer_->close();
  }

 private:
  StepObserver& inner_;
  PlantDriver& plant_;
  PlantShape shape_;
  std::unique_ptr<ShapeFramesWriter> writer_;
};

// Open-loop runs have no sensor of their own: the plant's truth is logged as measured. With estimator.type
// model the controller is given the estimate made of the sensor's readings.
std::unique_ptr<TipSensor> makeTipSensor(const Scenario& s) {
  std::unique_ptr<TipSensor> sensor = s.sensor ? s.sensor->make() : std::make_unique<IdealTipSensor>();
  if (s.estimator.type == "model") return std::make_unique<ModelTipEstimator>(std::move(sensor), s.estimator);
  return sensor;
}

void writeSummary(const std::filesystem::path& file, const Scenario& s, const LoadedPlugins& plugins,
                  const RunReport& r) {
  using nlohmann::json;
  const RunStatistics& st = r.statistics;
  json summary = {
      {"scenario", s.name},
      {"source_file", s.source_file},
      {"steps", st.rows > 0 ? st.rows - 1 : 0},
      {"steps_planned", s.steps},
      {"sample_time_s", s.sample_time_s},
      {"mode", s.mode},
      {"final_error_mm", s.openLoop() ? json() : json(st.final_error_mm)},
      {"max_error_mm", s.openLoop() ? json() : json(st.max_error_mm)},
      {"rms_error_mm", s.openLoop() ? json() : json(st.rms_error_mm)},
      {"final_position_mm", {st.final_position_mm.x(), st.final_position_mm.y(), st.final_position_mm.z()}},
      {"final_tip_age_s", st.final_tip_age_s},
      {"max_tension_N", st.max_tension_N},
      {"solve_time_us",
       {{"median", r.median_solve_us}, {"p99", r.p99_solve_us}, {"max", percentile(st.solve_times_us, 1.0)}}},
      {"solver_failures", st.solver_failures},
      {"solver_status_counts", st.solver_status_counts},
      {"tensions_unreachable_steps", st.unreachable_steps},
      {"safety_clamped_steps", st.clamped_steps},
      {"reference_mode", s.reference_mode},
      {"input_space", s.input_space},
      {"controller_plugin", plugins.controller_file},
      {"plant_driver", plugins.plant_file},
      {"plugins_sha256",
       {{"controller", r.controller_sha256.empty() ? json() : json(r.controller_sha256)},
        {"plant_driver", r.plant_sha256.empty() ? json() : json(r.plant_sha256)}}},
      {"controller_prediction_step_s", r.prediction_step_s},
      {"stylet_version", kStyletVersion},
      {"stylet_git_commit", kStyletGitCommit},
      {"state", r.state},
      {"stopped_early", r.state != "finished"},
      {"stop_reason", r.reason},
      {"safe_state_reached", r.outcome.safe_state_reached},
      {"wall_time_s", r.wall_time_s},
      {"simulated_time_s", st.simulated_time_s},
      {"real_time_factor", r.wall_time_s > 0 ? st.simulated_time_s / r.wall_time_s : 0.0},
  };
  json smoothness = {{"jump_threshold_N", kTensionJumpThresholdN}};
  int jumps = 0;
  double variation_N = 0.0;
  for (const TensionSmoothness& t : st.tension_smoothness) {
    smoothness["tendons"].push_back({{"largest_step_change_N", t.largest_step_change_N},
                                     {"total_variation_N", t.total_variation_N},
                                     {"jumps", t.jumps}});
    jumps += t.jumps;
    variation_N += t.total_variation_N;
  }
  smoothness["jumps"] = jumps;
  smoothness["total_variation_N"] = variation_N;
  summary["tension_smoothness"] = smoothness;
  std::vector<double> jitter_ms;
  for (double j : st.loop_jitter_s) jitter_ms.push_back(1e3 * std::abs(j));
  json realtime = {{"pacing", r.pacing},
                   {"scheduling", r.scheduling},
                   {"memory", r.memory},
                   {"deadline_misses", st.deadline_misses},
                   {"controller_overruns", st.overrun_steps},
                   {"slow_solves", st.slow_solves},
                   {"max_consecutive_overruns", s.safety.max_consecutive_overruns}};
  if (r.pacing != "none")
    realtime["loop_jitter_ms"] = {{"median", percentile(jitter_ms, 0.5)},
                                  {"p99", percentile(jitter_ms, 0.99)},
                                  {"max", percentile(jitter_ms, 1.0)},
                                  {"steps", jitter_ms.size()}};
  summary["realtime"] = realtime;
  if (r.has_twist) summary["final_tip_twist_rad"] = r.final_tip_twist_rad;
  if (r.shape_truncated) summary["centerline_truncated_at_points"] = s.max_shape_points;
  if (st.max_insertion_force_N) summary["max_insertion_force_N"] = *st.max_insertion_force_N;
  if (!s.openLoop()) {
    // With an estimator the errors are the estimate's, against the tip at the time it is given.
    summary["sensor"] = {{"type", s.sensor_type},
                         {"estimator", s.estimator.type},
                         {"rms_error_mm", st.rms_sensing_error_mm},
                         {"max_error_mm", st.max_sensing_error_mm},
                         {"readings", st.sensed_rows},
                         {"invalid_steps", st.sensor_invalid_rows}};
  }
  if (s.anatomy_scene) {
    json organs = json::object();
    for (const OrganClearance& c : r.clearances)
      organs[c.name] = {
          {"margin_mm", c.margin_mm},
          {"min_clearance_mm", std::isfinite(c.min_clearance_mm) ? json(c.min_clearance_mm) : json()},
          {"min_clearance_time_s", c.min_clearance_time_s},
          {"violated", c.first_violation_time_s.has_value()},
          {"first_violation_time_s", c.first_violation_time_s ? json(*c.first_violation_time_s) : json()}};
    json anatomy = {{"entry_hole", s.entry_hole.label},
                    {"needle_radius_mm", s.anatomy.needle_radius_mm},
                    {"violation", clearanceViolation(r.clearances).has_value()},
                    {"organs", organs}};
    if (s.anatomy_target_mm && st.rows > 0) {
      // The target itself, whatever reference led there (a planned path ends on it).
      const double error_mm = (st.final_position_mm - *s.anatomy_target_mm).norm();
      anatomy["target_error_mm"] = error_mm;
      anatomy["target_radius_mm"] = s.anatomy.target_radius_mm;
      anatomy["target_reached"] = error_mm <= s.anatomy.target_radius_mm;
    }
    summary["anatomy"] = anatomy;
  }
  if ((s.reference.type == ReferenceType::fixed || s.reference.type == ReferenceType::anatomy_target) &&
      s.reference.tolerance_mm > 0.0 && !s.openLoop())
    summary["target"] = {{"tolerance_mm", s.reference.tolerance_mm},
                         {"reached", st.final_error_mm <= s.reference.tolerance_mm}};
  json paper = json::object();
  if (s.paper_final_error_mm) paper["final_error_mm"] = *s.paper_final_error_mm;
  if (s.paper_max_error_mm) paper["max_error_mm"] = *s.paper_max_error_mm;
  if (!s.paper_figure.empty()) paper["figure"] = s.paper_figure;
  if (!paper.empty()) summary["paper"] = paper;
  writeFileAtomically(file, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace

LoadedPlugins loadScenarioPlugins(const Scenario& scenario) {
  LoadedPlugins plugins;
  if (scenario.openLoop()) {
    plugins.controller_file = "(open_loop.profile)";
    plugins.controller = std::make_unique<OpenLoopController>(OpenLoopProfile(scenario.open_loop_profile),
                                                              scenario.sample_time_s);
  } else {
    plugins.controller_file = locatePlugin(PluginKind::controller, scenario.controller_plugin).string();
    plugins.controller = loadControllerPlugin(plugins.controller_file, scenario.controller_config);
  }
  LoadedPlant plant = loadScenarioPlant(scenario);
  plugins.plant = std::move(plant.plant);
  plugins.plant_file = plant.file;
  return plugins;
}

LoadedPlant loadScenarioPlant(const Scenario& scenario) {
  LoadedPlant plant;
  plant.file = locatePlugin(PluginKind::driver, scenario.plant_driver).string();
  plant.plant = loadDriverPlugin(plant.file, scenario.plant_config);
  return plant;
}

// Closes an output file; a failure ends an otherwise good run as stopped (it was the last chance to report
// it).
template <typename Close>
void closeOrStop(ClosedLoopOutcome& outcome, Close&& close) {
  try {
    close();
  } catch (const OutputError& e) {
    if (outcome.stopped_early) return;  // already stopped, most likely by this same file
    outcome.stopped_early = true;
    outcome.stop_reason = e.what();
  }
}

std::string millimetres(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f mm", value);
  return text;
}

// A run that was to end on a target of some size, and ended outside it: what a table must not call ok. The
// reason says where the tip stopped (the target's frame: the entry hole's), so a run held behind an organ
// shows where it could get no nearer.
std::optional<std::string> targetMissed(const Scenario& s, const RunStatistics& st) {
  if (s.openLoop() || st.rows == 0) return std::nullopt;
  char at[96];
  std::snprintf(at, sizeof(at), " at [%.3f, %.3f, %.3f] mm", st.final_position_mm.x(),
                st.final_position_mm.y(), st.final_position_mm.z());
  if (s.anatomy_target_mm && s.anatomy.target_radius_mm > 0.0) {
    const double error_mm = (st.final_position_mm - *s.anatomy_target_mm).norm();
    if (!(error_mm <= s.anatomy.target_radius_mm))
      return "the tip ended " + millimetres(error_mm) + " from the target" + at +
             ", outside anatomy.target_radius_mm = " + millimetres(s.anatomy.target_radius_mm);
  }
  const bool fixed =
      s.reference.type == ReferenceType::fixed || s.reference.type == ReferenceType::anatomy_target;
  if (fixed && s.reference.tolerance_mm > 0.0 && !(st.final_error_mm <= s.reference.tolerance_mm))
    return "the tip ended " + millimetres(st.final_error_mm) + " from the fixed target" + at +
           ", outside reference.tolerance_mm = " + millimetres(s.reference.tolerance_mm);
  return std::nullopt;
}

// What a finished loop amounts to: finished, stopped (a safe stop), interrupted, or failed (the loop ran to
// the end but its results cannot be trusted).
void judge(const Scenario& scenario, RunReport& r) {
  const RunStatistics& st = r.statistics;
  const int steps = std::max(1, st.rows - 1);
  const std::optional<std::string> violation = clearanceViolation(r.clearances);
  if (r.outcome.interrupted) {
    r.state = "interrupted";
    r.reason = r.outcome.stop_reason;
  } else if (violation) {
    r.state = "failed";
    r.reason = *violation;
    if (r.outcome.stopped_early) r.reason += "; and it stopped: " + r.outcome.stop_reason;
  } else if (r.outcome.stopped_early) {
    r.state = "stopped";
    r.reason = r.outcome.stop_reason;
  } else if (!std::isfinite(st.final_error_mm) || !std::isfinite(st.max_error_mm) ||
             !st.final_position_mm.allFinite()) {
    r.state = "failed";
    r.reason = "the run produced non-finite results";
  } else if (st.solver_failures > scenario.safety.max_solver_failure_fraction * steps) {
    r.state = "failed";
    r.reason = "the controller found no converged solution on " + std::to_string(st.solver_failures) +
               " of " + std::to_string(steps) + " steps (more than safety.max_solver_failure_fraction)";
  } else if (const std::optional<std::string> missed = targetMissed(scenario, st)) {
    r.state = "failed";
    r.reason = *missed;
  } else {
    r.state = "finished";
  }
}

// events.log: one line per event with the host time since the run began, flushed as it happens; a hardware
// run also says each on stderr.
class EventLog {
 public:
  EventLog(const std::filesystem::path& file, bool echo) : file_(file), echo_(echo) {}
  void operator()(const std::string& event) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "%.6f ", t);
    file_ << stamp << event << '\n';
    file_.flush();
    if (echo_) std::fprintf(stderr, "%s\n", event.c_str());
  }
  void close() { file_.close(); }

 private:
  CheckedFile file_;
  bool echo_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

namespace {

// The run from its resolved scenario to its judged outcome, into `report`.
void runAndJudge(const Scenario& scenario, LoadedPlugins& plugins, const std::filesystem::path& out_dir,
                 bool hardware, bool show_progress, RunReport& report) {
  writeFileAtomically(
      out_dir / "scenario.resolved.yaml",
      "# " + scenario.source_file + " with every default filled in\n" + emitYaml(scenario.resolved));
  if (scenario.video && scenario.anatomy_scene)  // for the video to draw the organs
    writeOrganSurfaces(out_dir / "organs.csv", scenario.anatomy_scene->organs());
  const ReferenceTrajectory reference(scenario.reference);
  const std::unique_ptr<TipSensor> sensor = makeTipSensor(scenario);
  const SafetyLimiter limiter(scenario.safety);
  RunMetrics metrics;
  StepLog log(out_dir / "log.csv", out_dir / "timing.csv", metrics);
  ClosedLoopSettings settings;
  settings.sample_time_s = scenario.sample_time_s;
  settings.steps = scenario.steps;
  if (scenario.sensor) settings.max_sensor_loss_s = scenario.sensor->maxLostS();
  settings.stop_request = [] {
    return interruptionRequested() ? std::optional<std::string>(interruptionText()) : std::nullopt;
  };
  settings.wall_clock_pacing = scenario.wall_clock_pacing;
  settings.anatomy = scenario.anatomy_scene;
  EventLog events(out_dir / "events.log", hardware);
  settings.event = [&events](const std::string& e) { events(e); };
  if (scenario.sched_fifo_priority > 0 || scenario.lock_memory) {
    const RealtimeSetupResult setup = applyRealtimeSetup(scenario.sched_fifo_priority, scenario.lock_memory);
    report.scheduling = setup.scheduling;
    report.memory = setup.memory;
    events("scheduling: " + setup.scheduling + "; memory: " + setup.memory);
  }
  const auto start = std::chrono::steady_clock::now();
  {
    ShapeTrace shape(log, *plugins.plant, out_dir, scenario.shape_every_steps, scenario.max_shape_points);
    ShapeFramesTrace frames(shape, *plugins.plant, out_dir, scenario.video);
    OrganClearanceTrace clearance(frames, *plugins.plant, scenario.anatomy_scene, out_dir);
    ProgressObserver progress(clearance, scenario.name, scenario.steps, show_progress);
    report.outcome =
        runClosedLoop(*plugins.plant, *plugins.controller, reference, *sensor, limiter, settings, progress);
    report.has_twist = shape.hasTwist();
    report.final_tip_twist_rad = shape.finalTipTwist();
    report.shape_truncated = shape.truncated();
    closeOrStop(report.outcome, [&] { shape.close(); });
    closeOrStop(report.outcome, [&] { frames.close(); });
    closeOrStop(report.outcome, [&] { clearance.close(); });
    report.clearances = clearance.clearances();
  }
  closeOrStop(report.outcome, [&] { log.close(); });
  closeOrStop(report.outcome, [&] { events.close(); });
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.statistics = metrics.statistics();
  report.median_solve_us = percentile(report.statistics.solve_times_us, 0.5);
  report.p99_solve_us = percentile(report.statistics.solve_times_us, 0.99);
  judge(scenario, report);
}

}  // namespace

RunReport runScenario(const Scenario& scenario, LoadedPlugins& plugins, const RunFolder& folder,
                      bool show_progress) {
  const std::filesystem::path& out_dir = folder.path();
  RunReport report;
  if (!scenario.openLoop()) report.controller_sha256 = sha256OfFile(plugins.controller_file);
  report.plant_sha256 = sha256OfFile(plugins.plant_file);
  const bool hardware = plugins.plant->capabilities().hardware;
  report.pacing = scenario.wall_clock_pacing ? "wall_clock" : hardware ? "device" : "none";
  report.prediction_step_s = previewStepS(plugins.controller->timing(), scenario.sample_time_s);
  writeSummary(out_dir / "summary.json", scenario, plugins, report);  // state: running
  try {
    runAndJudge(scenario, plugins, out_dir, hardware, show_progress, report);
  } catch (const OutputError&) {
    throw;
  } catch (const std::exception& e) {
    // A sensor, file or plugin that fails at set-up (or later, outside the loop's own safe stops): the run
    // is over, and its summary says so instead of "running".
    report.state = "failed";
    report.reason = e.what();
    writeSummary(out_dir / "summary.json", scenario, plugins, report);
    return report;
  }
  writeSummary(out_dir / "summary.json", scenario, plugins, report);
  if (scenario.video && report.state != "interrupted") {
    try {
      VideoOptions video;
      video.run_dir = out_dir.string();
      video.progress = show_progress;
      mediaModule().make_run_video(video);
    } catch (const std::exception& e) {
      report.video_problem = e.what();
    }
  }
  if (scenario.plots && report.state != "interrupted") {
    RunPlotContent content{
        !scenario.openLoop(), report.has_twist, report.statistics.max_insertion_force_N.has_value(), {}};
    if (scenario.anatomy_scene)
      for (const OrganAtRisk& organ : scenario.anatomy_scene->organs())
        content.organs.push_back(organPlotOutlines(organ));
    report.plot_problem = writeRunPlots(out_dir, scenario.name, content);
  }
  return report;
}

RunReport failedRunReport(const Scenario& scenario, const RunFolder& folder, const std::string& reason) {
  RunReport report;
  report.state = "failed";
  report.reason = reason;
  writeSummary(folder.path() / "summary.json", scenario, LoadedPlugins{}, report);
  return report;
}

}  // namespace stylet
