#include "simulation/run_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

StepRecord step(int k, double time_s, double error_mm, double tension_N, const char* status) {
  StepRecord r;
  r.step = k;
  r.truth.time_s = time_s;
  r.truth.tip_position_mm = {0.0, 0.0, 10.0 * k};
  r.error_mm = error_mm;
  r.command.tendon_tensions_N = {tension_N, 0.0, 0.0};
  r.report.status_name = status;
  r.solve_time_us = 10.0 * (k + 1);
  return r;
}

TEST(RunMetrics, GathersTheRunsFiguresFromItsSteps) {
  RunMetrics metrics;
  metrics.onStep(step(0, 2.0, 3.0, 1.0, "converged"));
  StepRecord clamped = step(1, 2.5, 4.0, 7.0, "converged");
  clamped.clamped = true;
  clamped.report.solver_failed = true;
  metrics.onStep(clamped);
  StepRecord last = step(2, 3.0, 0.5, 99.0, "");
  last.final_row = true;  // no command was computed: its tension and solve time do not count
  metrics.onStep(last);
  const RunStatistics& s = metrics.statistics();
  EXPECT_EQ(s.rows, 3);
  EXPECT_DOUBLE_EQ(s.final_error_mm, 0.5);
  EXPECT_DOUBLE_EQ(s.max_error_mm, 4.0);
  EXPECT_NEAR(s.rms_error_mm, std::sqrt((9.0 + 16.0 + 0.25) / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.max_tension_N, 7.0);
  EXPECT_EQ(s.solve_times_us, (std::vector<double>{10.0, 20.0}));
  EXPECT_EQ(s.solver_status_counts.at("converged"), 2);
  EXPECT_EQ(s.solver_failures, 1);
  EXPECT_EQ(s.clamped_steps, 1);
  EXPECT_DOUBLE_EQ(s.simulated_time_s, 1.0) << "from the first step's clock, not from 0";
  EXPECT_EQ(s.final_position_mm, Eigen::Vector3d(0.0, 0.0, 20.0));
}

TEST(RunMetrics, TensionSmoothnessCountsEachCommandsChangeFromTheReleasedStart) {
  RunMetrics metrics;
  for (const auto& [k, tension] : std::vector<std::pair<int, double>>{{0, 0.5}, {1, 2.0}, {2, 1.5}, {3, 4.0}})
    metrics.onStep(step(k, 0.05 * k, 0.0, tension, "converged"));
  StepRecord last = step(4, 0.2, 0.0, 0.0, "");
  last.final_row = true;  // no command: no change
  metrics.onStep(last);
  const TensionSmoothness& tendon1 = metrics.statistics().tension_smoothness[0];
  EXPECT_DOUBLE_EQ(tendon1.largest_step_change_N, 2.5);
  EXPECT_DOUBLE_EQ(tendon1.total_variation_N, 0.5 + 1.5 + 0.5 + 2.5);
  EXPECT_EQ(tendon1.jumps, 2);  // 1.5 and 2.5 N; 0.5 N twice is below the 1 N threshold
  EXPECT_DOUBLE_EQ(metrics.statistics().tension_smoothness[1].total_variation_N, 0.0);
}

TEST(RunMetrics, TheSensorsOwnErrorCountsOnlyFreshValidReadings) {
  RunMetrics metrics;
  StepRecord fresh = step(0, 0.0, 0.0, 0.0, "converged");
  fresh.measured.tip_position_mm = {0.3, 0.0, 0.0};
  fresh.sensor_truth_mm = Eigen::Vector3d::Zero();
  metrics.onStep(fresh);
  StepRecord stale = fresh;
  stale.step = 1;
  stale.truth.time_s = 0.05;
  stale.sensor_fresh = false;
  stale.measured.tip_position_mm = {5.0, 0.0, 0.0};
  metrics.onStep(stale);
  StepRecord lost = stale;
  lost.step = 2;
  lost.truth.time_s = 0.1;
  lost.sensor_valid = false;
  metrics.onStep(lost);
  EXPECT_EQ(metrics.statistics().sensed_rows, 1);
  EXPECT_NEAR(metrics.statistics().max_sensing_error_mm, 0.3, 1e-12);
  EXPECT_EQ(metrics.statistics().sensor_invalid_rows, 1);
}

TEST(Percentile, InterpolatesBetweenSortedValues) {
  EXPECT_DOUBLE_EQ(percentile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(percentile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0}, 0.75), 1.75);
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0}, 1.0), 4.0);
}

}  // namespace
}  // namespace stylet
