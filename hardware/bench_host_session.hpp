#pragma once
/// @file
/// The host side of the bench protocol (docs/PROTOCOL.md) over a ByteLink: the handshake, acknowledged
/// requests and commands, heartbeats when due, and the newest state with the host's time of receipt. Errors
/// are BenchError with a one-line reason.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "hardware/byte_link.hpp"
#include "stylet_bench_protocol.h"

namespace stylet {

class BenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReceivedState {
  sbp_state state{};
  double host_time_s = 0.0;  ///< monotonic, when it arrived
};

/// "accepted", "refused: the actuators are disabled", ...
std::string ackResultText(std::uint8_t result);
/// "watchdog, e-stop" for a fault word.
std::string faultText(std::uint32_t faults);

class BenchHostSession {
 public:
  BenchHostSession(std::unique_ptr<ByteLink> link, double heartbeat_period_s);

  /// HELLO with a fresh session number, then DEVICE_INFO echoing it within timeout_s. Throws BenchError for
  /// silence, another protocol version or other units.
  sbp_device_info handshake(double timeout_s);
  /// ENABLE, DISABLE, ESTOP or REARM, and its ACK result within timeout_s (throws BenchError on none). With
  /// resend_period_s > 0 the request goes again (a new sequence) each time that passes without an ACK, and
  /// the first ACK of any copy answers: for DISABLE and ESTOP, which must get through a link that loses
  /// frames and mean the same sent twice.
  std::uint8_t request(std::uint8_t type, double timeout_s, double resend_period_s = 0.0);
  /// Sends a COMMAND; returns its sequence number.
  std::uint16_t sendCommand(const sbp_command& command);
  /// The ACK of `sequence` if it arrived (the first one: a duplicate cannot change it).
  std::optional<std::uint8_t> ackOf(std::uint16_t sequence) const;
  /// Reads whatever arrives within timeout_s (at least one read), sending heartbeats when due. Throws
  /// BenchError when the link fails.
  void pump(double timeout_s);
  /// The newest STATE (by its counter), if any came.
  const std::optional<ReceivedState>& latestState() const { return latest_; }
  /// Host time of the last STATE frame, repeated counter or not.
  double lastStateFrameHostS() const { return last_state_frame_s_; }
  /// Host time of the last STATE whose counter moved.
  double lastFreshStateHostS() const { return last_fresh_state_s_; }
  /// Host time of the last fresh STATE whose device time moved forward (a stopped clock stops it).
  double lastClockAdvanceHostS() const { return last_clock_advance_s_; }
  /// A device clock that ran backwards, or jumped further ahead between two fresh states than the host's
  /// clock moved plus `clock_jump_tolerance_s`: what and by how much. It stays until the next handshake.
  const std::optional<std::string>& clockProblem() const { return clock_problem_; }
  void setClockJumpTolerance(double seconds) { clock_jump_tolerance_s_ = seconds; }
  const sbp_decoder& decoder() const { return decoder_; }
  /// Frames dropped for a bad CRC, length or version within the last window_s.
  int recentBadFrames(double window_s) const;

 private:
  void send(const sbp_frame& frame);
  void handle(const sbp_frame& frame, double now_s);
  void checkClock(const ReceivedState& received);

  std::unique_ptr<ByteLink> link_;
  double heartbeat_period_s_;
  sbp_decoder decoder_{};
  std::uint16_t sequence_ = 0;
  std::uint32_t session_ = 0;
  double last_sent_s_ = 0.0, last_fresh_state_s_ = 0.0, last_state_frame_s_ = 0.0,
         last_clock_advance_s_ = 0.0;
  double clock_jump_tolerance_s_ = 0.05;
  std::optional<std::string> clock_problem_;
  std::optional<sbp_device_info> info_;
  std::optional<ReceivedState> latest_;
  // The most recent acknowledgements, by sequence (a small ring: only the last few matter).
  struct Ack {
    std::uint16_t sequence;
    std::uint8_t result;
    bool used;
  };
  Ack acks_[16] = {};
  unsigned next_ack_ = 0;
  double bad_frame_times_s_[32] = {};  // when the last bad frames were found (a ring)
  unsigned next_bad_ = 0, bad_seen_ = 0;
};

}  // namespace stylet
