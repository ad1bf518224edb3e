#pragma once
/// @file
/// The host's safety layer for one run, applied to every driver and independent of the controller: the
/// stateless limits of SafetyLimiter plus what needs a history: the tension's rate of change between
/// commands, the tip's workspace box, measurements that do not move forward (time or sequence), and measured
/// tensions that disagree with the commanded ones beyond a tolerance for a time. A device's own limits, when
/// it reports them, tighten the host's (the lower of the two applies).

#include <optional>
#include <string>

#include "simulation/plant_driver.hpp"
#include "simulation/safety_limiter.hpp"

namespace stylet {

class SafetySupervisor final {
 public:
  /// Throws std::invalid_argument on inconsistent limits.
  explicit SafetySupervisor(const SafetyLimits& limits);
  /// The lower of the host's limits and the device's; returns what changed, for the run's events.
  std::string tighten(const DeviceLimits& device);
  const SafetyLimits& limits() const { return limiter_.limits(); }

  /// A reason to stop, if the measurement cannot be trusted or the plant is beyond a limit.
  std::optional<std::string> checkMeasurement(const Measurement& measurement);
  /// A reason to stop, if the command is non-finite.
  std::optional<std::string> checkCommand(const Command& command) const;
  /// Clamps speed, tensions and the tensions' change since the last command sent (dt_s after it).
  LimitedCommand limit(const Command& command, double dt_s) const;
  /// The command as sent: the reference for rate limits and for the measured tensions.
  void noteSent(const Command& command) { last_sent_ = command; }

 private:
  SafetyLimiter limiter_;
  std::optional<Command> last_sent_;
  double previous_time_s_ = -1.0;
  std::uint64_t previous_sequence_ = 0;
  std::optional<double> disagreeing_since_s_;
};

}  // namespace stylet
