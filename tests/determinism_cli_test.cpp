// A simulated run's results depend on its scenario alone: not on the machine's load. Run alone (serial), as
// it loads both cores itself.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/cli_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using ::stylet::test::fileText;
using ::stylet::test::freshDir;
using ::stylet::test::Result;
using ::stylet::test::summary;

// Two CPU-bound processes beside a simulated run with a controller deadline no solve meets: the run is not
// held to the wall clock, so its log is the idle run's byte for byte.
TEST(Determinism, ASimulatedRunBesideTwoBusyProcessesWritesTheIdleRunsLogByteForByte) {
  const std::string run =
      "run scenarios/multibody/closed_loop_fixed_target_plus_y.yaml --set duration_s=2 "
      "--set safety.controller_deadline_s=0.00001 --set outputs.plots=false --out ";
  const fs::path idle = freshDir("determinism_idle"), busy = freshDir("determinism_busy");
  ASSERT_EQ(::stylet::test::runStyletWithin(run + idle.string(), 300).exit_code, 0);
  std::vector<pid_t> hogs;
  for (int i = 0; i < 2; ++i) {
    const pid_t pid = fork();
    if (pid == 0) {
      volatile unsigned long spin = 0;
      for (;;) spin = spin + 1;
    }
    hogs.push_back(pid);
  }
  const Result loaded = ::stylet::test::runStyletWithin(run + busy.string(), 300);
  for (pid_t pid : hogs) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  ASSERT_EQ(loaded.exit_code, 0) << loaded.output;
  EXPECT_EQ(fileText(idle / "log.csv"), fileText(busy / "log.csv"));
  EXPECT_GT(summary(busy)["realtime"]["slow_solves"].get<int>(), 0);  // counted, not acted on
  EXPECT_EQ(summary(busy)["realtime"]["controller_overruns"].get<int>(), 0);
}

}  // namespace
