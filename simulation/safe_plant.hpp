#pragma once
/// @file
/// The one path from the host to a plant. Every subcommand that moves a plant (the closed loop, open-loop
/// comparison, calibration insertions, sweeps, bench runs) goes through a SafePlant: it owns the plant's
/// lifecycle (start-up and shut-down written once, in plant_lifecycle.hpp) and applies the host's safety
/// layer to every command: the SafetySupervisor's checks of each measurement (workspace, depth, stale or
/// non-monotonic data, tension disagreement), non-finite commands refused, speed, tension and tension rate
/// clamped, the device's own limits where it reports them, and a command lifetime so a device stops by
/// itself when the host goes quiet. The destructor shuts a still-running plant down.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "simulation/clearance_guard.hpp"
#include "simulation/plant_lifecycle.hpp"
#include "simulation/safety_supervisor.hpp"

namespace stylet {

/// The supervisor stopped a step (the reason is the message); the plant is to be shut down.
class SafetyStop : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SafePlant final {
 public:
  /// Throws std::invalid_argument on inconsistent limits (as SafetySupervisor).
  SafePlant(PlantDriver& plant, const SafetyLimits& limits, PlantEventSink event = {});
  ~SafePlant();
  SafePlant(const SafePlant&) = delete;
  SafePlant& operator=(const SafePlant&) = delete;

  /// Configure, reset (a plant that resets itself), activate; the device's limits tighten the host's (an
  /// event says which). Throws what the plant throws.
  void start();
  /// Back to the plant's initial state between runs (calibration insertions); the supervisor's history
  /// restarts with the plant's clock. Throws PlantError for a plant that cannot reset itself: the host never
  /// resets hardware.
  void reset();

  /// The plant's measurement, unchecked. Throws what the plant throws.
  Measurement read() { return plant_.readMeasurement(); }
  /// A reason to stop, if the measurement cannot be trusted or the plant is beyond a limit.
  std::optional<std::string> checkMeasurement(const Measurement& measurement) {
    return supervisor_.checkMeasurement(measurement);
  }
  /// A reason to stop, if the command is unusable (non-finite).
  std::optional<std::string> checkCommand(const Command& command) const {
    return supervisor_.checkCommand(command);
  }
  /// Speed, tensions and the tensions' change over period_s since the last command sent, clamped.
  LimitedCommand limit(const Command& command, double period_s) const {
    return supervisor_.limit(command, period_s);
  }
  /// The organs at risk this plant must not carry the tip into (null: none); with
  /// safety.stop_before_organ_margin (the default) every step is checked against their margins.
  void guardOrgans(std::shared_ptr<const AnatomyScene> scene);
  /// Why the limited command, sent after `measured` for period_s, would cross an organ's margin: the stop's
  /// reason; nothing when it may go out (or no organ is guarded).
  std::optional<std::string> organRefusal(const Measurement& measured, const Command& limited,
                                          double period_s) const {
    return organ_guard_ ? organ_guard_->refusal(measured, limited, period_s) : std::nullopt;
  }
  /// The command stamped for sending: the next sequence number, valid for safety.command_lifetime_periods x
  /// period_s after answered_time_s (the plant-clock time of the measurement it answers).
  Command stamp(const Command& command, double answered_time_s, double period_s) const;
  /// Writes a command stamped by stamp() and notes it as the reference of the rate limit and the measured
  /// tensions. Throws what the plant throws.
  void send(const Command& stamped);
  void advance(double duration_s) { plant_.advance(duration_s); }

  /// For open-loop users: the measurement read and checked. Throws SafetyStop with the reason.
  Measurement readChecked();
  /// For open-loop and stepping users: one period: the command checked, limited, checked against the
  /// guarded organs, sent and the plant advanced by period_s. Throws SafetyStop with the reason. Returns what
  /// was sent and whether it was clamped.
  LimitedCommand step(const Command& wanted, const Measurement& answered, double period_s);

  /// Release, deactivate, cleanup (once; later calls return the first answer). Returns the failures, ""
  /// when the safe state was reached. Never throws.
  std::string shutDown() noexcept;

  const SafetyLimits& limits() const { return supervisor_.limits(); }
  PlantCapabilities capabilities() const { return plant_.capabilities(); }
  /// For what is not a command (the shape, the twist): read-only uses of the plant.
  PlantDriver& driver() { return plant_; }

 private:
  PlantDriver& plant_;
  SafetyLimits host_limits_;
  SafetySupervisor supervisor_;
  PlantEventSink event_;
  std::uint64_t next_sequence_ = 1;
  bool started_ = false;
  std::optional<std::string> shut_down_problems_;
  std::optional<ClearanceGuard> organ_guard_;
};

}  // namespace stylet
