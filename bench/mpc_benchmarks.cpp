// Solve time of the paper's MPC problem per NLopt algorithm, warm and cold, and one full 210-step scenario.
// Run: build/bin/stylet_benchmarks  (Release build; see README "Figures").

#include <benchmark/benchmark.h>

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
