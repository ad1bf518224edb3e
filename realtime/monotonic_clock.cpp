#include "realtime/monotonic_clock.hpp"

#include <cerrno>
#include <cmath>
#include <ctime>

namespace stylet {

double monotonicSeconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void sleepUntilSeconds(double deadline_s) {
  if (!(deadline_s > monotonicSeconds())) return;
  timespec until{};
  double whole = 0.0;
  const double fraction = std::modf(deadline_s, &whole);
  until.tv_sec = static_cast<time_t>(whole);
  until.tv_nsec = static_cast<long>(fraction * 1e9);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

}  // namespace stylet
