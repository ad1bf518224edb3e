// Cost of the multibody plant: one 200 mm open-loop insertion at 20 mm/s (10 s simulated) with a constant
// tension; the same with 7 N jumping between tendon pairs every 50 ms (what the tension-aware MPC does on the
// moving target); one 1 mm stage step (two equilibrium increments). Counters: real-time factor, Newton
// iterations and tangent factorizations per increment. Run: build/bin/stylet_multibody_benchmarks (Release
// build).

#include <benchmark/benchmark.h>

#include "simulation/multibody/multibody_plant.hpp"

namespace stylet {
namespace {

// 200 steps of 50 ms at 20 mm/s; tensions(step) gives each step's tendon tensions.
template <typename Tensions>
void insert200Millimetres(benchmark::State& state, Tensions tensions) {
  double iterations = 0, increments = 0, factorizations = 0;
  for (auto _ : state) {
    MultibodyPlant plant(MultibodyPlantSettings{});
    Command command;
    command.virtual_input(0) = 20.0;
    for (int step = 0; step < 200; ++step) {
      command.tendon_tensions_N = tensions(step);
      plant.writeCommand(command);
      plant.advance(0.05);
    }
    benchmark::DoNotOptimize(plant.readMeasurement());
    const QuasiStaticStatistics& statistics = plant.stylet().statistics();
    iterations += static_cast<double>(statistics.newton_iterations);
    increments += static_cast<double>(statistics.increments);
    factorizations += static_cast<double>(statistics.tangent_factorizations);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(10.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["newton_per_increment"] = iterations / increments;
  state.counters["factorizations_per_increment"] = factorizations / increments;
}

void insert200MillimetresOneTendon(benchmark::State& state) {
  const double tension_N = static_cast<double>(state.range(0));
  insert200Millimetres(state, [&](int) { return Eigen::Vector3d(tension_N, 0.0, 0.0); });
}
BENCHMARK(insert200MillimetresOneTendon)->Arg(0)->Arg(3)->Arg(7)->Unit(benchmark::kMillisecond);

void insert200MillimetresAlternatingTensions(benchmark::State& state) {
  insert200Millimetres(state, [](int step) {
    return step % 2 ? Eigen::Vector3d(0.0, 7.0, 7.0) : Eigen::Vector3d(7.0, 7.0, 0.0);
  });
}
BENCHMARK(insert200MillimetresAlternatingTensions)->Unit(benchmark::kMillisecond);

void stepOneMillimetre(benchmark::State& state) {
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.virtual_input(0) = 20.0;
  command.tendon_tensions_N << 3.0, 0.0, 0.0;
  plant.writeCommand(command);
  for (auto _ : state) {
    if (plant.readMeasurement().stage_position_mm > 180.0) {
      state.PauseTiming();
      plant.reset();
      plant.writeCommand(command);
      state.ResumeTiming();
    }
    plant.advance(0.05);
  }
}
BENCHMARK(stepOneMillimetre)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace stylet

BENCHMARK_MAIN();
