// The bench: the OncoReach test bench's microcontroller over a serial port or TCP, speaking the bench
// protocol (docs/PROTOCOL.md). configure() opens the link and shakes hands, activate() enables the actuators,
// advance() waits on the device's clock, release() disables them (tensions released, stage stopped). The host
// never re-arms, homes or resets it: a latched fault needs `rearm: true`, which a person sets.

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stylet/plugin_sdk.hpp>

#include "hardware/bench_host_session.hpp"
#include "realtime/monotonic_clock.hpp"

namespace stylet {
namespace {

using sdk::Error;

struct BenchDriverSettings {
  std::string connection, device, host;
  int baud_rate = 115200, port = 5760;
  double handshake_timeout_s = 2.0, ack_timeout_s = 0.2, heartbeat_period_s = 0.02, silence_timeout_s = 0.05,
         stale_state_timeout_s = 0.05, max_tip_age_s = 0.5;
  bool rearm = false;
};

std::int32_t toMicro(double value, double scale, const char* what) {
  const double scaled = std::round(value * scale);
  if (!std::isfinite(scaled) || std::abs(scaled) > 2.0e9)
    throw Error(STYLET_INVALID_INPUT, std::string(what) + " out of range");
  return static_cast<std::int32_t>(scaled);
}

class BenchDriver final : public sdk::Driver {
  // A link or protocol failure inside a call, as the device failure that call reports (the host's message
  // names the call).
  template <typename Body>
  auto guard(Body&& body) {
    if (!session_) throw Error(STYLET_INVALID_STATE, "not connected");
    try {
      return body();
    } catch (const BenchError& e) {
      throw Error(STYLET_DEVICE_FAILURE, e.what());
    }
  }

 public:
  explicit BenchDriver(const sdk::Config& config) {
    s_.connection = config.text("connection");
    s_.device = config.has("device") ? config.text("device") : "";
    s_.host = config.text("host");
    s_.baud_rate = static_cast<int>(config.integer("baud_rate"));
    s_.port = static_cast<int>(config.integer("port"));
    s_.handshake_timeout_s = config.number("handshake_timeout_s");
    s_.ack_timeout_s = config.number("ack_timeout_s");
    s_.heartbeat_period_s = config.number("heartbeat_period_s");
    s_.silence_timeout_s = config.number("silence_timeout_s");
    s_.stale_state_timeout_s = config.number("stale_state_timeout_s");
    s_.max_tip_age_s = config.number("max_tip_age_s");
    s_.rearm = config.boolean("rearm");
    if (s_.connection == "serial" && !supportedBaudRate(s_.baud_rate))
      throw Error(STYLET_INVALID_CONFIG, "baud_rate: " + std::to_string(s_.baud_rate) +
                                             " is not a standard rate (9600, 19200, 38400, 57600, 115200, "
                                             "230400, 460800, 500000, 921600, 1000000, 2000000, 4000000)");
  }

  static void declareKeys(sdk::KeyTable& keys) {
    keys.choice(
        "connection", {"serial", "tcp"}, "serial",
        "serial: a serial port (termios, raw 8N1); tcp: a TCP connection (the emulator on loopback).");
    keys.text("device", "", "The serial port, e.g. /dev/ttyACM0, or the emulator's pseudo-terminal.");
    keys.integer("baud_rate", "115200", "Serial baud rate (8N1).").atLeast(9600).atMost(4000000);
    keys.text("host", "127.0.0.1", "TCP host.");
    keys.integer("port", "5760", "TCP port.").atLeast(1).atMost(65535);
    keys.number("handshake_timeout_s", "s", "2", "Wait this long for DEVICE_INFO after HELLO.")
        .above(0)
        .atMost(60);
    keys.number("ack_timeout_s", "s", "0.2", "Wait this long for a request's or command's acknowledgement.")
        .above(0)
        .atMost(10);
    keys.number("heartbeat_period_s", "s", "0.02",
                "Send a frame at least this often; at most a quarter of the device's watchdog.")
        .above(0)
        .atMost(1);
    keys.number("silence_timeout_s", "s", "0.05", "No frame from the device this long is a device failure.")
        .above(0)
        .atMost(10);
    keys.number("stale_state_timeout_s", "s", "0.05",
                "STATE without a new counter this long (a hung device) is a device failure.")
        .above(0)
        .atMost(10);
    keys.number(
            "max_tip_age_s", "s", "0.5",
            "The bench tracker's tip older than this (its latency as the device reports it, plus the time "
            "since it last came; lost, or never seen) is a device failure.")
        .above(0)
        .atMost(60);
    keys.boolean(
        "rearm", "false",
        "Clear faults the device has latched, at configure. Only when a person has checked the bench.");
  }

  void configure() override {
    // Checked here, not at create(): a scenario names its port only when it is run (--set plant.device=...).
    if (s_.connection == "serial" && s_.device.empty())
      throw Error(STYLET_INVALID_CONFIG,
                  "configure: device: no serial port given (--set plant.device=/dev/ttyACM0, or the path "
                  "`stylet emulate --pty` printed)");
    // Any earlier link closes first: the port's lock belongs to the process, and closing an old descriptor of
    // the same port after the new one is open would drop it.
    session_.reset();
    std::unique_ptr<ByteLink> link;
    try {
      link = s_.connection == "serial" ? openSerialPort(s_.device, s_.baud_rate)
                                       : connectTcp(s_.host, s_.port, s_.handshake_timeout_s);
    } catch (const LinkError& e) {
      throw Error(STYLET_DEVICE_FAILURE, e.what());
    }
    session_ = std::make_unique<BenchHostSession>(std::move(link), s_.heartbeat_period_s);
    session_->setClockJumpTolerance(s_.stale_state_timeout_s);
    try {
      info_ = session_->handshake(s_.handshake_timeout_s);
      if (s_.heartbeat_period_s > 0.25e-3 * info_.watchdog_ms)
        throw BenchError("heartbeat_period_s " + std::to_string(s_.heartbeat_period_s) +
                         " s is longer than a quarter of the device's watchdog (" +
                         std::to_string(info_.watchdog_ms) + " ms)");
      waitForState("the first state");
      const std::uint32_t faults = session_->latestState()->state.faults;
      if (faults != 0 && !s_.rearm)
        throw BenchError("the device has latched faults (" + faultText(faults) +
                         "); check the bench, then re-arm with --set plant.rearm=true");
      if (faults != 0) {
        const std::uint8_t result = session_->request(SBP_REARM, s_.ack_timeout_s);
        if (result != SBP_ACK_ACCEPTED) throw BenchError("REARM " + ackResultText(result));
        waitForState("a state after REARM");
        const std::uint32_t left = session_->latestState()->state.faults;
        if (left != 0) throw BenchError("faults remain after REARM: " + faultText(left));
      }
      const double start = monotonicSeconds();  // the tracker must see the tip before a run may start
      while ((session_->latestState()->state.measured & SBP_MEASURED_TIP) == 0) {
        if (monotonicSeconds() - start > s_.max_tip_age_s)
          throw BenchError("the bench reports no tip position (is its tracker running?)");
        session_->pump(0.005);
      }
    } catch (const BenchError& e) {
      session_.reset();
      throw Error(STYLET_DEVICE_FAILURE, e.what());
    }
  }

  void activate() override {
    const std::uint8_t result = guard([&] { return session_->request(SBP_ENABLE, s_.ack_timeout_s); });
    if (result != SBP_ACK_ACCEPTED) throw Error(STYLET_DEVICE_FAILURE, "ENABLE " + ackResultText(result));
    deadline_device_s_.reset();
  }

  void deactivate() override { release(); }
  void cleanup() override { session_.reset(); }

  double clockS() const override {
    if (!session_ || !session_->latestState()) return 0.0;
    const ReceivedState& r = *session_->latestState();
    return 1e-6 * double(r.state.device_time_us) + (monotonicSeconds() - r.host_time_s);
  }

  void read(stylet_measurement& m) override {
    guard([&] {
      session_->pump(0.0);
      checkHealth();
      // The run's first step begins on a STATE as it arrives, not on one that was waiting (up to a state
      // period old, by the phase at which activation ended): its command then follows the device's clock by
      // the link's round trip.
      for (const double drained_s = monotonicSeconds();
           !deadline_device_s_ && session_->lastFreshStateHostS() <= drained_s;) {
        session_->pump(0.0002);
        checkHealth();
      }
      return 0;
    });
    const ReceivedState& r = *session_->latestState();
    const sbp_state& st = r.state;
    m.valid_fields =
        STYLET_MEASURED_STAGE_POSITION | STYLET_MEASURED_TENDON_TENSIONS | STYLET_MEASURED_HOST_TIME;
    m.time_s = 1e-6 * double(st.device_time_us);
    m.host_time_s = r.host_time_s;
    m.stage_position_mm = 1e-3 * st.stage_position_um;
    for (int i = 0; i < 3; ++i) m.tendon_tension_N[i] = 1e-3 * st.tension_mN[i];
    if (st.measured & SBP_MEASURED_TIP) {
      last_tip_ = st;
      last_tip_device_s_ = m.time_s;
    }
    // The tip's age: what the device says of its acquisition (a firmware of before says nothing: as old as
    // the STATE that carried it), plus the time since that STATE.
    double tip_age_s = 0.0;
    if (last_tip_) {
      m.valid_fields |=
          STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION | STYLET_MEASURED_TIP_AGE;
      for (int i = 0; i < 3; ++i) {
        m.tip_position_mm[i] = 1e-3 * last_tip_->tip_um[i];
        m.tip_direction[i] = 1e-6 * last_tip_->tip_direction_ppm[i];
      }
      tip_age_s = m.time_s - last_tip_device_s_ +
                  ((last_tip_->measured & SBP_MEASURED_TIP_AGE) != 0 ? 1e-6 * last_tip_->tip_age_us : 0.0);
      m.tip_age_s = tip_age_s;
    }
    if (st.measured & SBP_MEASURED_FORCE) {
      m.valid_fields |= STYLET_MEASURED_INSERTION_FORCE;
      m.insertion_force_N = 1e-3 * st.insertion_force_mN;
    }
    if (!last_tip_) throw Error(STYLET_DEVICE_FAILURE, "the bench tracker has not reported the tip");
    if (tip_age_s > s_.max_tip_age_s) {
      std::ostringstream why;
      why << "the bench tracker's tip is " << tip_age_s
          << " s old, more than max_tip_age_s = " << s_.max_tip_age_s << " s (has the tracker lost it?)";
      throw Error(STYLET_DEVICE_FAILURE, why.str());
    }
    if (!deadline_device_s_) deadline_device_s_ = m.time_s;  // advance() counts from the first measurement
    last_read_device_s_ = m.time_s;
  }

  void write(const stylet_command& c) override {
    sbp_command command{};
    command.insertion_speed_um_per_s = toMicro(c.insertion_speed_mm_per_s, 1e3, "insertion speed");
    for (int i = 0; i < 3; ++i) command.tension_mN[i] = toMicro(c.tendon_tension_N[i], 1e3, "tension");
    const double until_us = std::floor(c.valid_until_s * 1e6);
    command.valid_until_us =
        std::isfinite(until_us) ? static_cast<std::uint64_t>(std::max(0.0, until_us)) : ~std::uint64_t{0};
    // The firmware refuses a command valid further ahead than its bound; said here with the host's key to
    // change (the device's refusal only says "beyond the device's limits").
    if (const auto& latest = session_->latestState();
        latest && command.valid_until_us > latest->state.device_time_us + SBP_MAX_COMMAND_VALIDITY_US)
      throw Error(STYLET_INVALID_INPUT,
                  "the command is valid " +
                      std::to_string(
                          1e-6 * static_cast<double>(command.valid_until_us - latest->state.device_time_us)) +
                      " s ahead of the device's clock, beyond the " +
                      std::to_string(1e-6 * SBP_MAX_COMMAND_VALIDITY_US) +
                      " s the device accepts (SBP_MAX_COMMAND_VALIDITY_US): lower "
                      "safety.command_lifetime_periods (its lifetime is that many sample periods)");
    const std::uint16_t sequence = guard([&] { return session_->sendCommand(command); });
    const double end = monotonicSeconds() + s_.ack_timeout_s;
    for (;;) {
      if (const auto result = session_->ackOf(sequence)) {
        if (*result != SBP_ACK_ACCEPTED)
          throw Error(STYLET_DEVICE_FAILURE, "the device " + ackResultText(*result));
        return;
      }
      // A lost ACK: the state's applied sequence tells whether the command took effect.
      const auto& latest = session_->latestState();
      if (latest && latest->state.applied_command_sequence == sequence &&
          latest->host_time_s > end - s_.ack_timeout_s)
        return;
      if (monotonicSeconds() > end)
        throw Error(STYLET_DEVICE_FAILURE, "no acknowledgement of command " + std::to_string(sequence) +
                                               " within " + std::to_string(s_.ack_timeout_s) + " s");
      guard([&] {
        session_->pump(0.0005);
        checkHealth();  // silence is found as fast while an ACK is awaited
        return 0;
      });
    }
  }

  // Waits until a state of device time >= the last deadline + duration arrives: paced by the device's clock
  // with absolute deadlines, so the loop does not drift.
  void advance(double duration_s) override {
    if (!deadline_device_s_) throw Error(STYLET_INVALID_STATE, "no measurement read yet");
    *deadline_device_s_ += duration_s;
    const double half_period = 0.5e-3 * info_.state_period_ms;
    // A STATE at the deadline, and newer than the one last read: after a late step (a host stalled past the
    // next deadline) the next period begins with the next STATE, late, not again with the one just read.
    guard([&] {
      for (;;) {
        session_->pump(0.0002);
        checkHealth();
        const double latest_s = 1e-6 * double(session_->latestState()->state.device_time_us);
        if (latest_s >= *deadline_device_s_ - half_period && latest_s > last_read_device_s_) return 0;
      }
    });
  }

  void release() override {
    if (!session_) return;  // never connected: nothing to release
    try {
      // Sent again each two state periods without an ACK (the device answers within one): a release on a
      // link that corrupts frames gets through long before the watchdog's.
      const double resend_period_s = std::max(0.002, 2e-3 * info_.state_period_ms);
      const std::uint8_t result = session_->request(SBP_DISABLE, s_.ack_timeout_s, resend_period_s);
      if (result != SBP_ACK_ACCEPTED) throw BenchError("DISABLE " + ackResultText(result));
    } catch (const BenchError& e) {
      throw Error(STYLET_DEVICE_FAILURE, std::string(e.what()) + "; the device's watchdog (" +
                                             std::to_string(info_.watchdog_ms) +
                                             " ms) releases the tendons if the link is gone");
    }
  }

  uint32_t appliedInputs() const override { return STYLET_APPLIES_TENSIONS; }  // the drive takes tensions
  stylet_status deviceLimits(stylet_device_limits& limits) override {
    if (!session_) return STYLET_NOT_SUPPORTED;
    limits.max_tension_N = 1e-3 * info_.max_tension_mN;
    limits.max_insertion_speed_mm_per_s = 1e-3 * info_.max_speed_um_per_s;
    limits.min_insertion_speed_mm_per_s = 1e-3 * info_.min_speed_um_per_s;
    limits.max_depth_mm = 1e-3 * info_.max_depth_um;
    limits.max_tension_rate_N_per_s = 1e-3 * info_.max_tension_rate_mN_per_s;  // 0: not said
    return STYLET_OK;
  }

 private:
  void waitForState(const char* what) {
    const double end = monotonicSeconds() + s_.handshake_timeout_s;
    const double since = monotonicSeconds();
    while (!session_->latestState() || session_->lastFreshStateHostS() < since) {
      if (monotonicSeconds() > end) throw BenchError(std::string("no STATE (") + what + ") from the device");
      session_->pump(0.005);
    }
  }

  // Silence, a frozen state and device faults end the run: the device is then in (or going to) its safe
  // state.
  void checkHealth() {
    const double now = monotonicSeconds();
    // No STATE at all is a silent device (a dropped link); STATE that keeps coming with the same counter is a
    // hung one.
    if (now - session_->lastStateFrameHostS() > s_.silence_timeout_s)
      throw BenchError("the device has been silent: no STATE for " +
                       std::to_string(now - session_->lastStateFrameHostS()) + " s (link dropped?)");
    if (now - session_->lastFreshStateHostS() > s_.stale_state_timeout_s)
      throw BenchError("stale state: the device's state counter has not moved for " +
                       std::to_string(now - session_->lastFreshStateHostS()) + " s");
    // Its clock paces advance() and dates each command's validity: stopped, backwards or jumping, the device
    // has failed (and advance() would wait for a time that never comes).
    if (now - session_->lastClockAdvanceHostS() > s_.stale_state_timeout_s)
      throw BenchError("stale state: the device's clock has not advanced for " +
                       std::to_string(now - session_->lastClockAdvanceHostS()) +
                       " s while its state counter moves");
    if (const auto& clock = session_->clockProblem()) throw BenchError("stale state: " + *clock);
    // A frame or two lost to noise is what CRCs are for; many means the link cannot be trusted.
    const int bad = session_->recentBadFrames(0.5);
    if (bad >= 5)
      throw BenchError("the link is corrupting frames: " + std::to_string(bad) +
                       " bad CRCs or lengths in 0.5 s");
    const sbp_state& st = session_->latestState()->state;
    if (st.faults != 0)
      throw BenchError("the device reports faults: " + faultText(st.faults) + " (it is in its safe state)");
  }

  BenchDriverSettings s_;
  std::unique_ptr<BenchHostSession> session_;
  sbp_device_info info_{};
  std::optional<double> deadline_device_s_;
  double last_read_device_s_ = -1.0;  // the device time of the STATE the last read() gave
  std::optional<sbp_state> last_tip_;
  double last_tip_device_s_ = 0.0;
};

}  // namespace
}  // namespace stylet

STYLET_DRIVER_PLUGIN(stylet::BenchDriver, "bench",
                     "The OncoReach bench over a serial port or TCP (the bench protocol, docs/PROTOCOL.md)",
                     "1.0.0", STYLET_DRIVER_HARDWARE)
