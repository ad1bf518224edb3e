// Cost of the multibody plant: one 200 mm open-loop insertion at 20 mm/s (10 s simulated) with a constant
// tension, and one 1 mm stage step (two equilibrium increments). Counters: real-time factor and Newton
// iterations per increment. Run: build/bin/stylet_multibody_benchmarks (Release build).

#include <benchmark/benchmark.h>

#include "simulation/multibody/multibody_plant.hpp"

namespace stylet {
namespace {

void insert200Millimetres(benchmark::State& state) {
  const double tension_N = static_cast<double>(state.range(0));
  double iterations = 0, increments = 0;
  for (auto _ : state) {
    MultibodyPlant plant(MultibodyPlantSettings{});
    Command command;
    command.virtual_input(0) = 20.0;
    command.tendon_tensions_N << tension_N, 0.0, 0.0;
    for (int step = 0; step < 200; ++step) {
      plant.writeCommand(command);
      plant.advance(0.05);
    }
    benchmark::DoNotOptimize(plant.readMeasurement());
    iterations += static_cast<double>(plant.stylet().statistics().newton_iterations);
    increments += static_cast<double>(plant.stylet().statistics().increments);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(10.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["newton_per_increment"] = iterations / increments;
}
BENCHMARK(insert200Millimetres)->Arg(0)->Arg(3)->Arg(7)->Unit(benchmark::kMillisecond);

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
