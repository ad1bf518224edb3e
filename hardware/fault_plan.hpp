#pragma once
/// @file
/// Faults the emulator injects, each at a time (seconds after the host's first ENABLE of a session) or at a
/// random time drawn from a seed, for a duration or for good. Written as text, on the command line or in a
/// scenario's emulator.faults list: KIND@TIME[+DURATION][:VALUE], TIME a number or "random".
///
///   link_drop         nothing passes either way (a pulled cable)
///   corrupt_bytes     each byte either way has a bit flipped with probability VALUE (default 0.01)
///   delay_frames      frames to the host leave VALUE s late (default 0.2)
///   duplicate_frames  every chunk either way is delivered twice
///   stale_state       STATE repeats its last counter and time (a hung state task)
///   clock_stop        STATE's counter moves on, its device time stands still (a stopped clock)
///   clock_back        STATE's device time steps VALUE s back (default 1), its counter moves on
///   clock_jump        STATE's device time steps VALUE s ahead (default 1), its counter moves on
///   tension_stuck     load cell VALUE (tendon 1-3, default 1) holds its reading
///   tension_overshoot the tension loop settles at VALUE x the setpoint (default 1.5)
///   motor_stall       the stage motor stops moving
///   tracker_lost      the tracker sees no tip: STATE carries its last one, older each time
///   die               the emulator process exits at once, releasing nothing

#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

enum class FaultKind {
  link_drop,
  corrupt_bytes,
  delay_frames,
  duplicate_frames,
  stale_state,
  clock_stop,
  clock_back,
  clock_jump,
  tension_stuck,
  tension_overshoot,
  motor_stall,
  tracker_lost,
  die
};

struct FaultEvent {
  FaultKind kind = FaultKind::link_drop;
  double at_s = 0.0;
  double duration_s = -1.0;  ///< < 0: for good
  double value = 0.0;        ///< the kind's parameter (its default when not given)
  std::string text;          ///< as written

  bool activeAt(double t_s) const { return t_s >= at_s && (duration_s < 0.0 || t_s < at_s + duration_s); }
};

class FaultSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Parses one fault; "random" times are drawn uniformly in [random_from_s, random_to_s) from `random`.
/// Throws FaultSpecError naming the text and what was expected.
FaultEvent parseFault(const std::string& text, std::mt19937_64& random, double random_from_s = 1.0,
                      double random_to_s = 8.0);

const char* faultKindName(FaultKind kind);
/// The kinds' names, "link_drop|corrupt_bytes|...", for messages and docs.
std::string faultKindList();

}  // namespace stylet
