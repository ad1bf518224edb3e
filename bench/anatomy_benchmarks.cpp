// Organs at risk: a point's distance from a 10^4-triangle mesh (FCL), and the MPC's solve with three organs
// as clearance constraints at horizon 5 beside the same problem without them, in both input spaces.
// Run: build/bin/stylet_anatomy_benchmarks  (Release build; see README "Figures").

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "anatomy/organ_at_risk.hpp"
#include "controller/bilinear_mpc.hpp"

namespace stylet {
namespace {

// along_path: the points a needle passes, 0.5 mm apart past the organ (what runs, plans and solves ask);
// scattered: independent points anywhere within 15 mm of it (no query helps the next).
void meshPointDistance(benchmark::State& state, bool along_path) {
  // 2 x 71 x 70 = 9940 triangles, an ellipsoid of the bladder's size.
  const TriangleMesh mesh = ellipsoidMesh({0, 0, 0}, {30, 18, 25}, 71, 71);
  const auto organ = makeMeshOrgan(mesh);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> coordinate(-45, 45);
  std::vector<Eigen::Vector3d> points(1024);
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = along_path ? Eigen::Vector3d(8.0 + 3.0 * std::sin(0.01 * static_cast<double>(i)), -25.0,
                                             -40.0 + 0.5 * static_cast<double>(i % 160))
                           : Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(organ->toPoint(points[k]).distance_mm);
    k = (k + 1) % points.size();
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK_CAPTURE(meshPointDistance, along_path, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(meshPointDistance, scattered, false)->Unit(benchmark::kMicrosecond);

// Three organs around the straight path to a target 120 mm deep: a ball 2.8 mm beside it (the required
// clearance less 0.2 mm: the constraint is active as the tip passes), a capsule and an ellipsoid farther off.
std::vector<ClearanceConstraint> threeOrgans() {
  std::vector<OrganAtRisk> organs;
  OrganShape ball, capsule, ellipsoid;
  ball.center_mm = {6.8, 0, 60};
  ball.radius_mm = 4.0;
  capsule.kind = OrganShapeKind::capsule;
  capsule.start_mm = {0, -15, 0};
  capsule.end_mm = {0, -15, 130};
  capsule.radius_mm = 8.0;
  ellipsoid.kind = OrganShapeKind::ellipsoid;
  ellipsoid.center_mm = {0, 25, 80};
  ellipsoid.radii_mm = {20, 12, 18};
  std::vector<ClearanceConstraint> constraints;
  for (const auto& [name, shape] :
       {std::pair{"sigmoid", ball}, {"rectum", capsule}, {"bladder", ellipsoid}}) {
    const std::shared_ptr<const OrganGeometry> geometry = makeOrganGeometry(shape, {});
    ClearanceConstraint c;
    c.name = name;
    c.required_mm = 3.0;
    c.signed_distance = [geometry](const Eigen::Vector3d& p, Eigen::Vector3d& gradient) {
      const SignedDistance d = geometry->toPoint(p);
      gradient = d.gradient;
      return d.distance_mm;
    };
    constraints.push_back(std::move(c));
  }
  return constraints;
}

MpcSettings settingsFor(InputSpace space) {
  MpcSettings s;
  s.input_space = space;
  s.position_weight = {100, 100, 100};
  s.solver.algorithm = space == InputSpace::virtual_rates ? "LD_MMA" : kBoxIlqrAlgorithm;
  return s;
}

// The states of a constrained closed loop past the organs, so that every solve is one a run makes.
const std::vector<TipState>& constrainedTrajectory(InputSpace space) {
  static std::vector<TipState> virtual_states, tension_states;
  std::vector<TipState>& states = space == InputSpace::virtual_rates ? virtual_states : tension_states;
  if (!states.empty()) return states;
  BilinearMpc mpc(settingsFor(space), TensionMapping{});
  mpc.setClearanceConstraints(threeOrgans());
  const TensionMapping plant;
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = Eigen::Vector3d(0, 0, 120);
  states.push_back(makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  for (int k = 0; k < 100; ++k) {  // 100 steps of 1.2 mm: past the ball at 60 mm
    const MpcStepResult r = mpc.solve(states.back(), preview);
    const VirtualInput u = space == InputSpace::virtual_rates
                               ? r.virtual_input
                               : plant.virtualInputFromTensions(r.virtual_input(0), r.tensions.tensions_N);
    states.push_back(stepTipState(states.back(), u, 0.05, Discretization::euler_normalized));
  }
  states.pop_back();
  return states;
}

// The states where the unconstrained optimum would come too close (the constrained solver's own work).
std::vector<TipState> activeStates(InputSpace space) {
  BilinearMpc mpc(settingsFor(space), TensionMapping{});
  mpc.setClearanceConstraints(threeOrgans());
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = Eigen::Vector3d(0, 0, 120);
  std::vector<TipState> active;
  for (const TipState& x : constrainedTrajectory(space))
    if (mpc.solve(x, preview).constrained_solve) active.push_back(x);
  return active;
}

// states: the whole run past the organs (all), or its steps with an active clearance (active).
void solveWithOrgans(benchmark::State& state, InputSpace space, bool constrained, bool only_active = false) {
  static const std::vector<TipState> active_virtual = activeStates(InputSpace::virtual_rates),
                                     active_tensions = activeStates(InputSpace::tendon_tensions);
  const std::vector<TipState>& states =
      !only_active ? constrainedTrajectory(space)
                   : (space == InputSpace::virtual_rates ? active_virtual : active_tensions);
  BilinearMpc mpc(settingsFor(space), TensionMapping{});
  if (constrained) mpc.setClearanceConstraints(threeOrgans());
  Eigen::Matrix3Xd preview(3, mpc.previewLength());
  preview.colwise() = Eigen::Vector3d(0, 0, 120);
  std::size_t k = 0;
  long evaluations = 0, infeasible = 0, constrained_solves = 0;
  std::vector<double> times_us;
  for (auto _ : state) {
    if (k == 0) mpc.reset();
    const auto start = std::chrono::steady_clock::now();
    const MpcStepResult r = mpc.solve(states[k], preview);
    times_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    benchmark::DoNotOptimize(r.virtual_input);
    evaluations += r.evaluations;
    infeasible += r.status == MpcStatus::infeasible ? 1 : 0;
    constrained_solves += r.constrained_solve ? 1 : 0;
    k = (k + 1) % states.size();
  }
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
  state.counters["infeasible"] =
      benchmark::Counter(static_cast<double>(infeasible), benchmark::Counter::kAvgIterations);
  state.counters["constrained"] =
      benchmark::Counter(static_cast<double>(constrained_solves), benchmark::Counter::kAvgIterations);
  state.counters["states"] = static_cast<double>(states.size());
  // The median a run's summary.json reports, beside Google Benchmark's mean.
  std::nth_element(times_us.begin(), times_us.begin() + times_us.size() / 2, times_us.end());
  state.counters["median_us"] = times_us.empty() ? 0.0 : times_us[times_us.size() / 2];
}
BENCHMARK_CAPTURE(solveWithOrgans, virtual_unconstrained, InputSpace::virtual_rates, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solveWithOrgans, virtual_three_organs, InputSpace::virtual_rates, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solveWithOrgans, tensions_unconstrained, InputSpace::tendon_tensions, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solveWithOrgans, tensions_three_organs, InputSpace::tendon_tensions, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solveWithOrgans, virtual_three_organs_active, InputSpace::virtual_rates, true, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solveWithOrgans, tensions_three_organs_active, InputSpace::tendon_tensions, true, true)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace stylet

BENCHMARK_MAIN();
