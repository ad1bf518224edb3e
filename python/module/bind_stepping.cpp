// The plant behind the host's safety layer and the controller plugin, one step at a time, for the Python
// package: the same calls, in the same order, as the host's run loop (simulation/closed_loop_run.cpp), so a
// loop stepped from Python reproduces `stylet run`.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"
#include "plugins/plugin_loader.hpp"
#include "python/module/bindings.hpp"
#include "simulation/closed_loop_run.hpp"
#include "simulation/safe_plant.hpp"

namespace py = pybind11;

namespace stylet::python {
namespace {

using ScenarioPointer = std::shared_ptr<Scenario>;

// What one step sent and whether the safety layer clamped it, with the measurement after it.
struct StepOutcome {
  Measurement measurement;
  Command sent;
  bool clamped = false;
};

class Simulation final {
 public:
  explicit Simulation(ScenarioPointer scenario)
      : scenario_(std::move(scenario)),
        plant_(loadScenarioPlant(*scenario_)),
        reference_(scenario_->reference) {
    safe_ = std::make_unique<SafePlant>(*plant_.plant, scenario_->safety);
    safe_->guardOrgans(scenario_->anatomy_scene);  // the host's organ guard, as in `stylet run`
  }
  ~Simulation() { safe_->shutDown(); }
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Started (the plant's lifecycle, as a run's) or, when it is running, back to its initial state.
  Measurement reset() {
    if (running_ && !safe_->capabilities().can_reset)
      throw PlantError("this plant does not reset itself (hardware): the host never resets it");
    if (running_) {
      safe_->reset();
    } else {
      // A start after a stop is a new run's: the supervisor's history and the command sequence start over.
      if (started_before_) {
        if (safe_->capabilities().can_reset) leaveLatchedFault();
        safe_ = std::make_unique<SafePlant>(*plant_.plant, scenario_->safety);
        safe_->guardOrgans(scenario_->anatomy_scene);
      }
      safe_->start();
      running_ = started_before_ = true;
    }
    return last_ = readChecked();
  }

  // One loop period: the command checked, limited and sent, the plant advanced, its measurement checked.
  StepOutcome step(const Command& command) {
    if (!running_) throw PlantError("the simulation is not running: reset() starts it");
    StepOutcome out;
    try {
      const LimitedCommand limited = safe_->step(command, last_, scenario_->sample_time_s);
      out.sent = limited.command;
      out.clamped = limited.clamped;
    } catch (const SafetyStop& e) {
      throw SafetyStop(stopText(e.what()));
    } catch (const PlantError& e) {
      throw PlantError(stopText(e.what()));
    }
    out.measurement = last_ = readChecked();
    return out;
  }

  // Tensions released and insertion stopped; the plant's lifecycle ended. Returns the problems, "" if none.
  std::string close() {
    running_ = false;
    return safe_->shutDown();
  }

  py::object shape() {
    PlantShape shape;
    if (!plant_.plant->readShape(shape) || shape.centerline_mm.empty()) return py::none();
    py::array_t<double> points({static_cast<py::ssize_t>(shape.centerline_mm.size()), py::ssize_t{3}});
    auto view = points.mutable_unchecked<2>();
    for (std::size_t i = 0; i < shape.centerline_mm.size(); ++i)
      for (int j = 0; j < 3; ++j) view(static_cast<py::ssize_t>(i), j) = shape.centerline_mm[i](j);
    return py::object(points);
  }

  Eigen::Vector3d reference(double time_s) const { return reference_.positionAt(time_s); }
  Eigen::Matrix3Xd preview(double time_s, int length, double step_s) const {
    Eigen::Matrix3Xd out(3, length);
    reference_.sample(time_s, step_s, out);
    return out;
  }

  py::dict appliedInputs() const {
    const std::optional<AppliedInputs> applied = plant_.plant->appliedInputs();
    py::dict out;
    out["known"] = applied.has_value();
    out["virtual_inputs"] = applied && applied->virtual_inputs;
    out["tensions"] = applied && applied->tensions;
    return out;
  }
  bool hardware() const { return plant_.plant->capabilities().hardware; }
  const std::string& pluginFile() const { return plant_.file; }

  // The C++ loop the Python one is measured against: `steps` periods of `command`, [s].
  double timeLoop(const Command& command, int steps) {
    reset();
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) step(command);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

 private:
  // A simulator that stopped itself holds its fault latched, and the shut-down could not close it: reset()
  // is the person's asking, so the fault is cleared and the plant closed, to be started as new. (Hardware
  // keeps its fault for a person at the device: its start then refuses, saying so.)
  void leaveLatchedFault() {
    for (auto call : {&PlantDriver::clearFault, &PlantDriver::cleanup}) {
      try {
        (plant_.plant.get()->*call)();
      } catch (const PlantError&) {
        // Not in that state (a plant that stopped cleanly is closed already).
      }
    }
  }

  Measurement readChecked() {
    try {
      return safe_->readChecked();
    } catch (const SafetyStop& e) {
      throw SafetyStop(stopText(e.what()));
    }
  }
  // A stop, as a run's: the plant shut down (tensions released, insertion stopped), then the reason.
  std::string stopText(const std::string& reason) {
    const std::string problems = close();
    return reason + (problems.empty() ? "; tensions released, insertion stopped" : "; " + problems);
  }

  ScenarioPointer scenario_;
  LoadedPlant plant_;
  ReferenceTrajectory reference_;
  std::unique_ptr<SafePlant> safe_;
  Measurement last_;
  bool running_ = false, started_before_ = false;
};

class Controller final {
 public:
  explicit Controller(ScenarioPointer scenario) : scenario_(std::move(scenario)) {
    if (scenario_->mode != "closed_loop")
      throw PluginLoadError(scenario_->source_file + ": mode is " + scenario_->mode +
                            ": no controller plugin (only closed loops have one)");
    file_ = locatePlugin(PluginKind::controller, scenario_->controller_plugin).string();
    controller_ = loadControllerPlugin(file_, scenario_->controller_config);
    // The scenario's safety limits; a run adds the device's own once its plant has started.
    controller_->setLimits(actuationLimits(scenario_->safety));
    timing_ = controller_->timing();
    if (auto problem = timingProblem(timing_, scenario_->sample_time_s))
      throw PluginLoadError(file_ + ": " + *problem);
  }
  void reset() {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> turn(busy_);
    controller_->reset();
  }
  std::pair<Command, py::dict> solve(const Measurement& measurement, const Eigen::Matrix3Xd& preview) {
    if (preview.cols() != timing_.preview_length)
      throw py::value_error("reference_preview: expected 3 x " + std::to_string(timing_.preview_length) +
                            " points (timing.preview_length), got 3 x " + std::to_string(preview.cols()));
    ControllerReport report;
    Command command;
    auto start = std::chrono::steady_clock::now();
    {
      py::gil_scoped_release release;
      // A plugin instance is one controller's state: threads sharing it take turns (released before the GIL
      // is taken back, so no thread waits for the other's GIL while holding this).
      const std::lock_guard<std::mutex> turn(busy_);
      start = std::chrono::steady_clock::now();  // the solve, not the wait for a turn
      command = controller_->update(measurement, preview, report);
    }
    const double solve_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    py::dict out;
    out["status"] = report.status_name;
    out["solver_status"] = report.solver_status;
    out["iterations"] = report.iterations;
    out["cost"] = report.cost;
    out["solver_failed"] = report.solver_failed;
    out["tensions_unreachable"] = report.tensions_unreachable;
    out["tension_saturated"] = report.tension_saturated;
    out["solve_time_us"] = solve_us;
    return {command, out};
  }
  int previewLength() const { return timing_.preview_length; }
  double previewStepS() const { return stylet::previewStepS(timing_, scenario_->sample_time_s); }
  const std::string& pluginFile() const { return file_; }

 private:
  ScenarioPointer scenario_;
  std::string file_;
  std::unique_ptr<TipController> controller_;
  ControllerTiming timing_;
  std::mutex busy_;  ///< held by the thread in reset() or solve()
};

Measurement makeMeasurement(const Eigen::Vector3d& tip_mm, const Eigen::Vector3d& direction, double time_s,
                            double stage_mm, std::optional<Eigen::Vector3d> tensions_N) {
  Measurement m;
  m.tip_position_mm = tip_mm;
  m.tip_direction = direction;
  m.time_s = time_s;
  m.stage_position_mm = stage_mm;
  if (tensions_N) {
    m.tendon_tensions_N = *tensions_N;
    m.has_tendon_tensions = true;
  }
  return m;
}

Command makeCommand(const Eigen::Vector3d& virtual_inputs, const Eigen::Vector3d& tensions_N) {
  Command c;
  c.virtual_input = virtual_inputs;
  c.tendon_tensions_N = tensions_N;
  return c;
}

}  // namespace

void bindStepping(py::module_& m) {
  py::class_<Measurement>(m, "_Measurement")
      .def(py::init(&makeMeasurement), py::arg("tip_mm"), py::arg("direction"), py::arg("time_s"),
           py::arg("stage_mm"), py::arg("tensions_N"))
      .def_readonly("time_s", &Measurement::time_s)
      .def_readonly("sequence", &Measurement::sequence)
      .def_readonly("tip_mm", &Measurement::tip_position_mm)
      .def_readonly("direction", &Measurement::tip_direction)
      .def_readonly("tip_age_s", &Measurement::tip_age_s)
      .def_readonly("stage_mm", &Measurement::stage_position_mm)
      .def_property_readonly("tensions_N",
                             [](const Measurement& x) -> std::optional<Eigen::Vector3d> {
                               if (!x.has_tendon_tensions) return std::nullopt;
                               return x.tendon_tensions_N;
                             })
      .def_property_readonly("insertion_force_N", [](const Measurement& x) -> std::optional<double> {
        if (!x.has_insertion_force) return std::nullopt;
        return x.insertion_force_N;
      });
  py::class_<Command>(m, "_Command")
      .def(py::init(&makeCommand), py::arg("virtual_inputs"), py::arg("tensions_N"))
      .def_readonly("sequence", &Command::sequence)
      .def_readonly("valid_until_s", &Command::valid_until_s)
      .def_readonly("virtual_inputs", &Command::virtual_input)
      .def_readonly("tensions_N", &Command::tendon_tensions_N);
  py::class_<StepOutcome>(m, "_StepOutcome")
      .def_readonly("measurement", &StepOutcome::measurement)
      .def_readonly("sent", &StepOutcome::sent)
      .def_readonly("clamped", &StepOutcome::clamped);
  py::class_<Simulation>(m, "_Simulation")
      .def(py::init<ScenarioPointer>(), py::arg("scenario"))
      .def("reset", &Simulation::reset)
      .def("step", &Simulation::step, py::arg("command"))
      // The same from plain numbers (no array conversions: the Python loop's cost stays small).
      .def(
          "step_virtual",
          [](Simulation& sim, double u_s, double u_x, double u_y) {
            return sim.step(makeCommand(Eigen::Vector3d(u_s, u_x, u_y), Eigen::Vector3d::Zero()));
          },
          py::arg("u_s"), py::arg("u_x"), py::arg("u_y"))
      .def(
          "step_tensions",
          [](Simulation& sim, double u_s, double t1, double t2, double t3) {
            return sim.step(makeCommand(Eigen::Vector3d(u_s, 0.0, 0.0), Eigen::Vector3d(t1, t2, t3)));
          },
          py::arg("u_s"), py::arg("t1"), py::arg("t2"), py::arg("t3"))
      .def("close", &Simulation::close)
      .def("shape", &Simulation::shape)
      .def("reference", &Simulation::reference, py::arg("time_s"))
      .def("preview", &Simulation::preview, py::arg("time_s"), py::arg("length"), py::arg("step_s"))
      .def("applied_inputs", &Simulation::appliedInputs)
      .def_property_readonly("hardware", &Simulation::hardware)
      .def_property_readonly("plugin_file", &Simulation::pluginFile)
      .def("_time_loop", &Simulation::timeLoop, py::arg("command"), py::arg("steps"));
  py::class_<Controller>(m, "_Controller")
      .def(py::init<ScenarioPointer>(), py::arg("scenario"))
      .def("reset", &Controller::reset)
      .def("solve", &Controller::solve, py::arg("measurement"), py::arg("reference_preview"))
      .def_property_readonly("preview_length", &Controller::previewLength)
      .def_property_readonly("preview_step_s", &Controller::previewStepS)
      .def_property_readonly("plugin_file", &Controller::pluginFile);
}

}  // namespace stylet::python
