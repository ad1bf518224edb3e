#include "simulation/safe_plant.hpp"

namespace stylet {

SafePlant::SafePlant(PlantDriver& plant, const SafetyLimits& limits, PlantEventSink event)
    : plant_(plant), host_limits_(limits), supervisor_(limits), event_(std::move(event)) {}

SafePlant::~SafePlant() {
  if (started_) shutDown();
}

void SafePlant::start() {
  started_ = true;  // from here on a failure still shuts the plant down
  shut_down_problems_.reset();
  const std::optional<DeviceLimits> device = startPlant(plant_, event_);
  if (device) {
    const std::string changed = supervisor_.tighten(*device);
    if (event_)
      event_("device limits applied: " +
             (changed.empty() ? std::string("none lower than the host's") : changed));
  }
}

void SafePlant::reset() {
  if (!plant_.capabilities().can_reset)
    throw PlantError("the plant cannot reset itself, and the host never resets hardware");
  plant_.reset();
  // The plant's clock restarts at 0 s: a fresh history, with the device's limits kept.
  SafetySupervisor fresh(host_limits_);
  if (const std::optional<DeviceLimits> device = plant_.deviceLimits()) fresh.tighten(*device);
  supervisor_ = fresh;
}

Command SafePlant::stamp(const Command& command, double answered_time_s, double period_s) const {
  Command stamped = command;
  stamped.sequence = next_sequence_;
  stamped.valid_until_s = answered_time_s + supervisor_.limits().command_lifetime_periods * period_s;
  return stamped;
}

void SafePlant::send(const Command& stamped) {
  if (stamped.sequence != next_sequence_)
    throw PlantError("a command not stamped by the host's safety layer");
  plant_.writeCommand(stamped);
  ++next_sequence_;
  supervisor_.noteSent(stamped);
}

Measurement SafePlant::readChecked() {
  const Measurement measurement = plant_.readMeasurement();
  if (auto problem = supervisor_.checkMeasurement(measurement)) throw SafetyStop(*problem);
  return measurement;
}

void SafePlant::guardOrgans(std::shared_ptr<const AnatomyScene> scene) {
  organ_guard_.reset();
  if (scene && supervisor_.limits().stop_before_organ_margin) organ_guard_.emplace(std::move(scene));
}

LimitedCommand SafePlant::step(const Command& wanted, const Measurement& answered, double period_s) {
  if (auto problem = supervisor_.checkCommand(wanted)) throw SafetyStop(*problem);
  LimitedCommand limited = supervisor_.limit(wanted, period_s);
  if (auto problem = organRefusal(answered, limited.command, period_s)) throw SafetyStop(*problem);
  limited.command = stamp(limited.command, answered.time_s, period_s);
  send(limited.command);
  plant_.advance(period_s);
  return limited;
}

std::string SafePlant::shutDown() noexcept {
  if (!shut_down_problems_) {
    shut_down_problems_ = shutDownPlant(plant_, event_);
    started_ = false;
  }
  return *shut_down_problems_;
}

}  // namespace stylet
