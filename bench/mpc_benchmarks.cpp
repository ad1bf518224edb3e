// Solve time of the paper's MPC problem per NLopt algorithm, warm and cold; of the shipped tension-space
// problem per solver with ideal and with noisy measurements; and one full 210-step scenario.
// Run: build/bin/stylet_benchmarks  (Release build; see README "Figures").

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "apps/scenario/scenario.hpp"
#include "controller/bilinear_mpc.hpp"
#include "plugins/plugin_loader.hpp"
#include "sensing/ideal_tip_sensor.hpp"
#include "simulation/closed_loop_run.hpp"

namespace stylet {
namespace {

// The states a closed-loop run to paper target 1 passes through, so every solve is a realistic one.
std::vector<TipState> paperTrajectory(const Eigen::Vector3d& target) {
  BilinearMpc mpc(MpcSettings{}, TensionMapping{});
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = target;
  std::vector<TipState> states{makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ())};
  for (int k = 0; k < 210; ++k) {
    const MpcStepResult r = mpc.solve(states.back(), preview);
    states.push_back(stepTipState(states.back(), r.virtual_input, 0.05, Discretization::euler_normalized));
  }
  states.pop_back();
  return states;
}

void solvePaperProblem(benchmark::State& state, const char* algorithm, bool warm, InputSpace space) {
  const Eigen::Vector3d target(5, -15, 150);
  static const std::vector<TipState> states = paperTrajectory(target);
  MpcSettings settings;
  settings.solver.algorithm = algorithm;
  settings.input_space = space;
  if (space == InputSpace::tendon_tensions) settings.position_weight = Eigen::Vector3d(100, 100, 100);
  BilinearMpc mpc(settings, TensionMapping{});
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = target;
  std::size_t k = 0;
  long evaluations = 0;
  for (auto _ : state) {
    if (!warm || k == 0) mpc.reset();
    const MpcStepResult r = mpc.solve(states[k], preview);
    benchmark::DoNotOptimize(r.virtual_input);
    evaluations += r.evaluations;
    k = (k + 1) % states.size();
  }
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}

#define STYLET_SOLVE_BENCHMARK(ALGORITHM)                                                              \
  BENCHMARK_CAPTURE(solvePaperProblem, ALGORITHM##_warm, #ALGORITHM, true, InputSpace::virtual_rates)  \
      ->Unit(benchmark::kMicrosecond);                                                                 \
  BENCHMARK_CAPTURE(solvePaperProblem, ALGORITHM##_cold, #ALGORITHM, false, InputSpace::virtual_rates) \
      ->Unit(benchmark::kMicrosecond);

STYLET_SOLVE_BENCHMARK(LD_MMA)
STYLET_SOLVE_BENCHMARK(LD_LBFGS)
STYLET_SOLVE_BENCHMARK(LD_SLSQP)
STYLET_SOLVE_BENCHMARK(LD_CCSAQ)
BENCHMARK_CAPTURE(solvePaperProblem, tensions_LD_MMA_warm, "LD_MMA", true, InputSpace::tendon_tensions)
    ->Unit(benchmark::kMicrosecond);

// The shipped multibody closed loops' tension-space problem (20 stages, isotropic Q, the plugin's change
// penalty and rate limit) along a helix at 20 mm/s, as the moving target.
MpcSettings shippedTensionSpace(const char* algorithm) {
  MpcSettings s;
  s.input_space = InputSpace::tendon_tensions;
  s.horizon = 20;
  s.position_weight = Eigen::Vector3d(100, 100, 100);
  s.max_insertion_speed_mm_per_s = 20.0;
  s.tension_change_weight = 20.0;
  s.max_tension_rate_N_per_s = 20.0;
  s.solver.algorithm = algorithm;
  s.solver.relative_x_tolerance = 1e-8;
  s.solver.relative_cost_tolerance = 1e-10;  // the plugin's
  s.solver.max_evaluations = 500;
  return s;
}

Eigen::Vector3d helixAt(double t_s) {
  const double z = 20.0 * t_s, angle = 2.0 * M_PI * z / 250.0;
  return {2.5 * (std::cos(angle) - 1.0), 2.5 * std::sin(angle), z};
}

void helixPreview(int step, Eigen::Matrix3Xd& preview) {
  for (int i = 0; i < preview.cols(); ++i) preview.col(i) = helixAt(0.05 * (step + i));
}

// What the controller measures along a closed loop to the helix on the geometric model: the truth, or the
// truth with Gaussian noise of 0.06 mm per axis and 0.004 rad on the direction (the camera's order).
std::vector<TipState> helixMeasurements(bool noisy) {
  BilinearMpc mpc(shippedTensionSpace("LD_LBFGS"), TensionMapping{});
  const TensionMapping plant;
  std::mt19937_64 generator(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  TipState truth = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  std::vector<TipState> measured;
  for (int k = 0; k < 200; ++k) {
    TipState seen = truth;
    if (noisy) {
      for (int j = 0; j < 3; ++j) seen(j) += 0.06 * normal(generator);
      for (int j = 3; j < 6; ++j) seen(j) += 0.004 * normal(generator);
      seen.tail<3>().normalize();
    }
    measured.push_back(seen);
    helixPreview(k, preview);
    const MpcStepResult r = mpc.solve(seen, preview);
    truth = stepTipState(truth, plant.virtualInputFromTensions(r.virtual_input(0), r.tensions.tensions_N),
                         0.05, Discretization::euler_normalized);
  }
  return measured;
}

// One receding-horizon solve a step along that loop, warm-started from the step before as in a run.
void solveShippedTensionProblem(benchmark::State& state, const char* algorithm, bool noisy) {
  static const std::vector<TipState> ideal = helixMeasurements(false), with_noise = helixMeasurements(true);
  const std::vector<TipState>& measured = noisy ? with_noise : ideal;
  BilinearMpc mpc(shippedTensionSpace(algorithm), TensionMapping{});
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  std::size_t k = 0;
  long evaluations = 0;
  for (auto _ : state) {
    if (k == 0) mpc.reset();
    helixPreview(static_cast<int>(k), preview);
    const MpcStepResult r = mpc.solve(measured[k], preview);
    benchmark::DoNotOptimize(r.tensions.tensions_N);
    evaluations += r.evaluations;
    k = (k + 1) % measured.size();
  }
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}

#define STYLET_TENSION_BENCHMARK(NAME, ALGORITHM)                               \
  BENCHMARK_CAPTURE(solveShippedTensionProblem, NAME##_ideal, ALGORITHM, false) \
      ->Unit(benchmark::kMicrosecond);                                          \
  BENCHMARK_CAPTURE(solveShippedTensionProblem, NAME##_noisy, ALGORITHM, true)->Unit(benchmark::kMicrosecond);

STYLET_TENSION_BENCHMARK(tensions_box_ilqr, kBoxIlqrAlgorithm)
STYLET_TENSION_BENCHMARK(tensions_LD_LBFGS, "LD_LBFGS")
STYLET_TENSION_BENCHMARK(tensions_LD_MMA, "LD_MMA")

class NullObserver final : public StepObserver {
 public:
  void onStep(const StepRecord&) override {}
};

// The whole host loop through both plugins, as `stylet run` does it, without file output.
void fullPaperScenario(benchmark::State& state) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  auto controller = loadControllerPlugin(s.controller_plugin, s.controller_config);
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  const ReferenceTrajectory reference(s.reference);
  const SafetyLimiter limiter(s.safety);
  IdealTipSensor sensor;
  NullObserver observer;
  for (auto _ : state) {
    const ClosedLoopOutcome outcome = runClosedLoop(*plant, *controller, reference, sensor, limiter,
                                                    loopSettings(s.sample_time_s, s.steps), observer);
    benchmark::DoNotOptimize(outcome.steps_completed);
  }
}
BENCHMARK(fullPaperScenario)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stylet

BENCHMARK_MAIN();
