#pragma once
/// @file
/// The host's monotonic clock in seconds and absolute-time sleeps on it (clock_nanosleep with
/// TIMER_ABSTIME), so that a loop paced by deadlines t0 + k * period never drifts.

namespace stylet {

/// CLOCK_MONOTONIC [s].
double monotonicSeconds();
/// Sleeps until the monotonic clock reads deadline_s (returns at once when it is past); resumes after
/// signals.
void sleepUntilSeconds(double deadline_s);

}  // namespace stylet
