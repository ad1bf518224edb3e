#include "realtime/monotonic_clock.hpp"

#include <gtest/gtest.h>

#include "realtime/realtime_setup.hpp"

namespace stylet {
namespace {

TEST(MonotonicClock, AbsoluteSleepsWakeAtTheirDeadlineNotBefore) {
  const double start = monotonicSeconds();
  for (int k = 1; k <= 20; ++k) {
    const double deadline = start + 0.002 * k;
    sleepUntilSeconds(deadline);
    EXPECT_GE(monotonicSeconds(), deadline);
  }
  // Twenty periods of 2 ms end at 40 ms however long each wake-up took: no drift accumulates.
  EXPECT_GE(monotonicSeconds() - start, 0.040);
  const double before = monotonicSeconds();
  sleepUntilSeconds(before - 1.0);  // in the past: returns at once
  EXPECT_LT(monotonicSeconds() - before, 0.5);
}

TEST(RealtimeSetup, ReportsWhatItDidOrWhyItWasRefused) {
  const RealtimeSetupResult off = applyRealtimeSetup(0, false);
  EXPECT_EQ(off.scheduling, "off");
  EXPECT_EQ(off.memory, "off");
  const RealtimeSetupResult tried = applyRealtimeSetup(10, false);
  if (tried.scheduling_granted)
    EXPECT_EQ(tried.scheduling, "SCHED_FIFO priority 10");
  else
    EXPECT_EQ(tried.scheduling.rfind("refused: ", 0), 0u) << tried.scheduling;
}

}  // namespace
}  // namespace stylet
