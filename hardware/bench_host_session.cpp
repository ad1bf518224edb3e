#include "hardware/bench_host_session.hpp"

#include <algorithm>
#include <random>
#include <sstream>
#include <vector>

#include "realtime/monotonic_clock.hpp"

namespace stylet {

std::string ackResultText(std::uint8_t result) {
  switch (result) {
    case SBP_ACK_ACCEPTED:
      return "accepted";
    case SBP_ACK_REFUSED_DISABLED:
      return "refused: the actuators are disabled";
    case SBP_ACK_REFUSED_FAULT:
      return "refused: a fault is latched";
    case SBP_ACK_REFUSED_LIMIT:
      return "refused: beyond the device's limits";
    case SBP_ACK_REFUSED_STALE:
      return "refused: stale (not newer than the last applied, or expired)";
    default:
      return "refused: unknown result " + std::to_string(result);
  }
}

std::string faultText(std::uint32_t faults) {
  char text[200];
  sbp_describe_faults(faults, text, sizeof(text));
  return text;
}

BenchHostSession::BenchHostSession(std::unique_ptr<ByteLink> link, double heartbeat_period_s)
    : link_(std::move(link)), heartbeat_period_s_(heartbeat_period_s) {
  sbp_decoder_init(&decoder_);
  std::random_device entropy;
  session_ = entropy();
}

void BenchHostSession::send(const sbp_frame& frame) {
  std::uint8_t bytes[SBP_MAX_FRAME];
  const std::size_t size = sbp_encode(&frame, bytes, sizeof(bytes));
  try {
    link_->write(bytes, size, 0.05);
  } catch (const LinkError& e) {
    throw BenchError(e.what());
  }
  last_sent_s_ = monotonicSeconds();
}

void BenchHostSession::handle(const sbp_frame& frame, double now_s) {
  if (frame.type == SBP_STATE) {
    ReceivedState received;
    if (sbp_read_state(&frame, &received.state) != 0) return;
    last_state_frame_s_ = now_s;
    // A repeated counter (a duplicated frame or a frozen state task) is not news.
    const auto ahead =
        latest_ ? static_cast<std::uint16_t>(received.state.state_counter - latest_->state.state_counter)
                : std::uint16_t{1};
    const bool fresh = ahead != 0 && ahead < 0x8000u;
    if (!fresh) return;
    received.host_time_s = now_s;
    checkClock(received);
    latest_ = received;
    last_fresh_state_s_ = now_s;
  } else if (frame.type == SBP_DEVICE_INFO) {
    sbp_device_info info{};
    if (sbp_read_device_info(&frame, &info) == 0 && info.host_session == session_) info_ = info;
  } else if (frame.type == SBP_ACK) {
    sbp_ack ack{};
    if (sbp_read_ack(&frame, &ack) != 0) return;
    if (ackOf(ack.acked_sequence)) return;  // a duplicated frame's second ACK says nothing new
    acks_[next_ack_++ % 16] = {ack.acked_sequence, ack.result, true};
  }
}

// The device's clock paces the host's loop and dates every command's validity: it must move forward with the
// state counter, and no faster than the host's own clock (a frame may come late, never early).
void BenchHostSession::checkClock(const ReceivedState& received) {
  if (!latest_) {
    last_clock_advance_s_ = received.host_time_s;
    return;
  }
  const std::uint64_t before_us = latest_->state.device_time_us, now_us = received.state.device_time_us;
  if (now_us > before_us) last_clock_advance_s_ = received.host_time_s;
  if (clock_problem_) return;
  std::ostringstream what;
  if (now_us < before_us) {
    what << "the device's clock ran backwards, from " << 1e-6 * double(before_us) << " s to "
         << 1e-6 * double(now_us) << " s";
    clock_problem_ = what.str();
    return;
  }
  const double device_step_s = 1e-6 * double(now_us - before_us);
  const double host_step_s = received.host_time_s - latest_->host_time_s;
  if (device_step_s > host_step_s + clock_jump_tolerance_s_) {
    what << "the device's clock jumped " << device_step_s << " s ahead while the host's moved " << host_step_s
         << " s";
    clock_problem_ = what.str();
  }
}

void BenchHostSession::pump(double timeout_s) {
  const double end = monotonicSeconds() + timeout_s;
  do {
    const double now = monotonicSeconds();
    if (now - last_sent_s_ >= heartbeat_period_s_) {
      sbp_frame beat;
      const sbp_heartbeat message{static_cast<std::uint64_t>(now * 1e6)};
      sbp_make_heartbeat(&beat, sequence_++, &message);
      send(beat);
    }
    std::uint8_t buffer[1024];
    const double wait =
        std::min(std::max(0.0, end - now), std::max(0.0, last_sent_s_ + heartbeat_period_s_ - now));
    std::size_t got = 0;
    try {
      got = link_->read(buffer, sizeof(buffer), wait);
    } catch (const LinkError& e) {
      throw BenchError(e.what());
    }
    const std::uint8_t* data = buffer;
    sbp_frame frame;
    const double arrived = monotonicSeconds();
    for (;;) {
      const sbp_decode_result result = sbp_decode(&decoder_, &data, &got, &frame);
      if (result == SBP_DECODE_NONE) break;
      if (result == SBP_DECODE_FRAME) {
        handle(frame, arrived);
      } else {
        bad_frame_times_s_[next_bad_++ % 32] = arrived;
        ++bad_seen_;
      }
    }
  } while (monotonicSeconds() < end);
}

sbp_device_info BenchHostSession::handshake(double timeout_s) {
  info_.reset();
  latest_.reset();
  clock_problem_.reset();
  ++session_;
  sbp_frame hello;
  const sbp_hello message{SBP_PROTOCOL_VERSION, session_};
  sbp_make_hello(&hello, sequence_++, &message);
  const double end = monotonicSeconds() + timeout_s;
  double next_hello = 0.0;
  while (!info_) {
    const double now = monotonicSeconds();
    if (now >= end)
      throw BenchError(link_->name() + ": no DEVICE_INFO answer to HELLO within " +
                       std::to_string(timeout_s) +
                       " s (is the device connected and powered, the port and baud rate right?)");
    if (now >= next_hello) {  // HELLO again every 0.25 s: the first may meet a device still booting
      send(hello);
      next_hello = now + 0.25;
    }
    pump(std::min(0.01, end - now));
  }
  if (info_->protocol_version != SBP_PROTOCOL_VERSION)
    throw BenchError(link_->name() + ": the device speaks protocol version " +
                     std::to_string(info_->protocol_version) + ", this host " +
                     std::to_string(SBP_PROTOCOL_VERSION));
  if (info_->units != 1)
    throw BenchError(link_->name() + ": the device reports units " + std::to_string(info_->units) +
                     "; this host knows only 1 (um, mN, us)");
  return *info_;
}

int BenchHostSession::recentBadFrames(double window_s) const {
  const double since = monotonicSeconds() - window_s;
  int count = 0;
  for (unsigned i = 0; i < std::min(bad_seen_, 32u); ++i) count += bad_frame_times_s_[i] >= since ? 1 : 0;
  return count;
}

std::optional<std::uint8_t> BenchHostSession::ackOf(std::uint16_t sequence) const {
  for (const Ack& a : acks_)
    if (a.used && a.sequence == sequence) return a.result;
  return std::nullopt;
}

std::uint8_t BenchHostSession::request(std::uint8_t type, double timeout_s, double resend_period_s) {
  const auto sendOne = [&] {
    sbp_frame frame;
    const std::uint16_t sequence = sequence_++;
    sbp_make_empty(&frame, type, sequence);
    send(frame);
    return sequence;
  };
  std::vector<std::uint16_t> sent{sendOne()};
  const double start = monotonicSeconds(), end = start + timeout_s;
  double next_resend = resend_period_s > 0.0 ? start + resend_period_s : end;
  for (;;) {
    for (const std::uint16_t sequence : sent)
      if (const auto result = ackOf(sequence)) return *result;
    const double now = monotonicSeconds();
    if (now >= end)
      throw BenchError(
          link_->name() + ": no acknowledgement within " + std::to_string(timeout_s) + " s" +
          (sent.size() > 1 ? " (sent " + std::to_string(sent.size()) + " times)" : std::string()));
    if (now >= next_resend) {
      sent.push_back(sendOne());
      next_resend = now + resend_period_s;
    }
    pump(std::min(0.002, std::max(0.0, std::min(end, next_resend) - now)));
  }
}

std::uint16_t BenchHostSession::sendCommand(const sbp_command& command) {
  sbp_frame frame;
  const std::uint16_t sequence = sequence_++;
  sbp_make_command(&frame, sequence, &command);
  send(frame);
  return sequence;
}

}  // namespace stylet
