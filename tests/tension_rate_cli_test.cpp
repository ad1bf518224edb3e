// End-to-end tests of the tension rate bound: every command a closed loop sends changes each tension by at
// most the rate limit times the period, from the released start on, across a sensor outage, and when the
// host's own limit is the lower one (the controller is told and plans within it, so the host clamps nothing).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace stylet {
namespace {

using test::freshDir;
using test::runStylet;
using test::summary;
namespace fs = std::filesystem;

const std::string kFixedTarget = "scenarios/multibody/closed_loop_fixed_target_plus_y.yaml";

struct LoggedCommands {
  std::vector<std::array<double, 3>> tensions_N;  // as sent, one row a step (the final row holds none)
  int clamped_steps = 0, dropout_steps = 0;
};

LoggedCommands loggedCommands(const fs::path& run) {
  std::ifstream in(run / "log.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t tension = column("tension1_N"), clamped = column("clamped"), status = column("status"),
                    sensor = column("sensor_status");
  LoggedCommands out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < header.size() - 1 || cells.at(status) == "final") continue;
    out.tensions_N.push_back(
        {std::stod(cells.at(tension)), std::stod(cells.at(tension + 1)), std::stod(cells.at(tension + 2))});
    out.clamped_steps += cells.at(clamped) == "1";
    out.dropout_steps += cells.at(sensor) == "dropout";
  }
  return out;
}

// The largest change of any tension from one command to the next, the first from the released 0 N.
double largestChangeN(const LoggedCommands& commands) {
  std::array<double, 3> previous{0.0, 0.0, 0.0};
  double largest = 0.0;
  for (const auto& tensions : commands.tensions_N) {
    for (int j = 0; j < 3; ++j) largest = std::max(largest, std::abs(tensions[j] - previous[j]));
    previous = tensions;
  }
  return largest;
}

TEST(TensionRate, TheBoundHoldsAtEveryStepFromStartUpAndAcrossASensorDropout) {
  const fs::path out = freshDir("tension_rate_dropout");
  const auto run = runStylet("run " + kFixedTarget + " --out " + out.string() +
                             " --set sensor.type=gaussian --set sensor.dropout_start_s=3"
                             " --set sensor.dropout_duration_s=0.5 --set outputs.plots=false");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const LoggedCommands commands = loggedCommands(out);
  ASSERT_EQ(commands.tensions_N.size(), 280u);
  EXPECT_EQ(commands.dropout_steps, 10);
  // The plugin's default, 20 N/s, at 50 ms a step: 1 N (the log's ten digits round it).
  EXPECT_LE(largestChangeN(commands), 1.0 + 1e-8);
  EXPECT_GT(largestChangeN(commands), 0.9);  // the bound was met, so it was what held the change
  EXPECT_EQ(commands.clamped_steps, 0);      // the controller planned within it; the host clamped nothing
  const auto s = summary(out);
  EXPECT_EQ(s["state"], "finished");
  EXPECT_LE(s["final_error_mm"].get<double>(), 0.05);
  EXPECT_EQ(s["tension_smoothness"]["jumps"], 0);
}

TEST(TensionRate, ALowerHostLimitReachesTheControllerWhichPlansWithinIt) {
  const fs::path out = freshDir("tension_rate_host_limit");
  const auto run = runStylet("run " + kFixedTarget + " --out " + out.string() +
                             " --set safety.max_tension_rate_N_per_s=8 --set outputs.plots=false");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const LoggedCommands commands = loggedCommands(out);
  EXPECT_LE(largestChangeN(commands), 0.4 + 1e-8);  // 8 N/s x 50 ms
  EXPECT_GT(largestChangeN(commands), 0.35);
  EXPECT_EQ(commands.clamped_steps, 0);
}

}  // namespace
}  // namespace stylet
