#include "hardware/fault_plan.hpp"

#include <cmath>
#include <cstdlib>

namespace stylet {
namespace {

struct KindInfo {
  FaultKind kind;
  const char* name;
  double default_value, min_value, max_value;
};

constexpr KindInfo kKinds[] = {
    {FaultKind::link_drop, "link_drop", 0, 0, 0},
    {FaultKind::corrupt_bytes, "corrupt_bytes", 0.01, 0, 1},
    {FaultKind::delay_frames, "delay_frames", 0.2, 0, 10},
    {FaultKind::duplicate_frames, "duplicate_frames", 0, 0, 0},
    {FaultKind::stale_state, "stale_state", 0, 0, 0},
    {FaultKind::clock_stop, "clock_stop", 0, 0, 0},
    {FaultKind::clock_back, "clock_back", 1, 0.001, 1e6},
    {FaultKind::clock_jump, "clock_jump", 1, 0.001, 1e6},
    {FaultKind::tension_stuck, "tension_stuck", 1, 1, 3},
    {FaultKind::tension_overshoot, "tension_overshoot", 1.5, 0, 10},
    {FaultKind::motor_stall, "motor_stall", 0, 0, 0},
    {FaultKind::tracker_lost, "tracker_lost", 0, 0, 0},
    {FaultKind::die, "die", 0, 0, 0},
};

double number(const std::string& text, const std::string& part, const char* what) {
  char* end = nullptr;
  const double value = std::strtod(part.c_str(), &end);
  if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(value))
    throw FaultSpecError("fault '" + text + "': " + what + " '" + part + "' is not a number");
  return value;
}

}  // namespace

const char* faultKindName(FaultKind kind) {
  for (const KindInfo& k : kKinds)
    if (k.kind == kind) return k.name;
  return "?";
}

std::string faultKindList() {
  std::string list;
  for (const KindInfo& k : kKinds) list += (list.empty() ? "" : "|") + std::string(k.name);
  return list;
}

FaultEvent parseFault(const std::string& text, std::mt19937_64& random, double random_from_s,
                      double random_to_s) {
  const std::size_t at = text.find('@');
  if (at == std::string::npos)
    throw FaultSpecError("fault '" + text + "': expected KIND@TIME[+DURATION][:VALUE], KIND one of " +
                         faultKindList());
  FaultEvent event;
  event.text = text;
  const std::string name = text.substr(0, at);
  const KindInfo* info = nullptr;
  for (const KindInfo& k : kKinds)
    if (name == k.name) info = &k;
  if (info == nullptr)
    throw FaultSpecError("fault '" + text + "': unknown kind '" + name + "', expected one of " +
                         faultKindList());
  event.kind = info->kind;
  std::string rest = text.substr(at + 1);
  const std::size_t colon = rest.find(':');
  event.value = info->default_value;
  if (colon != std::string::npos) {
    if (info->max_value == info->min_value)
      throw FaultSpecError("fault '" + text + "': " + name + " takes no value");
    event.value = number(text, rest.substr(colon + 1), "value");
    if (event.value < info->min_value || event.value > info->max_value)
      throw FaultSpecError("fault '" + text + "': value must lie in [" + std::to_string(info->min_value) +
                           ", " + std::to_string(info->max_value) + "]");
    rest = rest.substr(0, colon);
  }
  const std::size_t plus = rest.find('+');
  if (plus != std::string::npos) {
    event.duration_s = number(text, rest.substr(plus + 1), "duration");
    if (!(event.duration_s > 0.0)) throw FaultSpecError("fault '" + text + "': duration must be above 0 s");
    rest = rest.substr(0, plus);
  }
  if (rest == "random") {
    event.at_s = std::uniform_real_distribution<double>(random_from_s, random_to_s)(random);
  } else {
    event.at_s = number(text, rest, "time");
    if (event.at_s < 0.0) throw FaultSpecError("fault '" + text + "': time must be >= 0 s");
  }
  if (event.kind == FaultKind::tension_stuck && event.value != std::floor(event.value))
    throw FaultSpecError("fault '" + text + "': the tendon is 1, 2 or 3");
  return event;
}

}  // namespace stylet
