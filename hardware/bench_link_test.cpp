// The host's session against the firmware over a real pseudo-terminal and a loopback TCP connection.
#include <gtest/gtest.h>

#include <thread>

#include "hardware/bench_emulator.hpp"
#include "hardware/bench_host_session.hpp"
#include "realtime/monotonic_clock.hpp"

namespace stylet {
namespace {

class StillPlant final : public PlantDriver {
 public:
  void reset() override {}
  Measurement readMeasurement() override {
    Measurement m;
    m.time_s = time_s;
    m.tip_position_mm = {0.0, 0.0, 5.0};
    return m;
  }
  void writeCommand(const Command& c) override { last = c; }
  void advance(double dt) override { time_s += dt; }
  void release() override {}
  Command last;
  double time_s = 0.0;
};

// Runs the emulator on its own thread until the test ends.
struct RunningEmulator {
  RunningEmulator(std::unique_ptr<ByteLink> device_link, EmulatorSettings settings = {})
      : link(std::move(device_link)), emulator(plant, settings, [](const std::string&) {}) {
    thread = std::thread([this] {
      emulator.serve(*link, [this] {
        // A test may hold the emulator's loop up once, as a busy machine would.
        if (const double hold_s = hold_up_s.exchange(0.0); hold_s > 0.0)
          sleepUntilSeconds(monotonicSeconds() + hold_s);
        return stop.load();
      });
    });
  }
  ~RunningEmulator() {
    stop = true;
    thread.join();
  }
  StillPlant plant;
  std::unique_ptr<ByteLink> link;
  BenchEmulator emulator;
  std::atomic<bool> stop{false};
  std::atomic<double> hold_up_s{0.0};
  std::thread thread;
};

void exerciseSession(BenchHostSession& host, RunningEmulator& device) {
  const sbp_device_info info = host.handshake(2.0);
  EXPECT_EQ(info.watchdog_ms, 100);
  EXPECT_EQ(host.request(SBP_ENABLE, 0.5), SBP_ACK_ACCEPTED);
  host.pump(0.02);
  ASSERT_TRUE(host.latestState().has_value());
  const double device_now = 1e-6 * double(host.latestState()->state.device_time_us);
  sbp_command command{};
  command.tension_mN[0] = 1500;
  command.valid_until_us = static_cast<std::uint64_t>((device_now + 1.0) * 1e6);
  const std::uint16_t sequence = host.sendCommand(command);
  const double end = monotonicSeconds() + 0.5;
  while (!host.ackOf(sequence) && monotonicSeconds() < end) host.pump(0.002);
  ASSERT_TRUE(host.ackOf(sequence).has_value());
  EXPECT_EQ(*host.ackOf(sequence), SBP_ACK_ACCEPTED);
  host.pump(0.3);  // heartbeats keep the watchdog quiet; the tension rises
  EXPECT_EQ(host.latestState()->state.faults, 0u);
  EXPECT_EQ(host.latestState()->state.applied_command_sequence, sequence);
  EXPECT_GT(host.latestState()->state.tension_mN[0], 1300);
  EXPECT_GT(device.plant.last.tendon_tensions_N(0), 1.3);
  EXPECT_EQ(host.request(SBP_DISABLE, 0.5), SBP_ACK_ACCEPTED);
}

TEST(BenchLink, AHostSessionRunsOverAPseudoTerminal) {
  PseudoTerminal pty;
  RunningEmulator device(pty.takeMaster());
  BenchHostSession host(openSerialPort(pty.slavePath(), 115200), 0.02);
  exerciseSession(host, device);
}

TEST(BenchLink, AHostSessionRunsOverLoopbackTcp) {
  TcpListener listener(0);
  std::unique_ptr<ByteLink> client;
  std::thread connect([&] { client = connectTcp("127.0.0.1", listener.port(), 2.0); });
  std::unique_ptr<ByteLink> server = listener.accept(2.0);
  connect.join();
  ASSERT_TRUE(server && client);
  RunningEmulator device(std::move(server));
  BenchHostSession host(std::move(client), 0.02);
  exerciseSession(host, device);
}

// A host session over a pseudo-terminal to an emulator, after the handshake, its actuators enabled.
struct EnabledSession {
  EnabledSession() {
    host.handshake(2.0);
    EXPECT_EQ(host.request(SBP_ENABLE, 0.5), SBP_ACK_ACCEPTED);
  }
  PseudoTerminal pty;
  RunningEmulator device{pty.takeMaster()};
  BenchHostSession host{openSerialPort(pty.slavePath(), 115200), 0.02};
};

TEST(BenchLink, SilenceFromTheHostFiresTheDevicesWatchdog) {
  EnabledSession session;
  BenchHostSession& host = session.host;
  sleepUntilSeconds(monotonicSeconds() + 0.2);  // no heartbeat for 200 ms
  host.pump(0.02);
  ASSERT_TRUE(host.latestState().has_value());
  EXPECT_EQ(host.latestState()->state.faults, SBP_FAULT_WATCHDOG);
  EXPECT_EQ(host.latestState()->state.enabled, 0);
  // Reconnection: a new session sees the fault still latched, and must re-arm deliberately.
  host.handshake(2.0);
  host.pump(0.02);
  EXPECT_EQ(host.latestState()->state.faults, SBP_FAULT_WATCHDOG);
  EXPECT_EQ(host.request(SBP_ENABLE, 0.5), SBP_ACK_REFUSED_FAULT);
  EXPECT_EQ(host.request(SBP_REARM, 0.5), SBP_ACK_ACCEPTED);
  EXPECT_EQ(host.request(SBP_ENABLE, 0.5), SBP_ACK_ACCEPTED);
}

// On a link that flips a bit in 2 % of the bytes either way, a request or its ACK is lost about 40 % of the
// time (9-13 of 20 sent once were answered in five runs); sent again each 10 ms until one copy is
// acknowledged, every DISABLE gets through within 80 ms, under the device's 100 ms watchdog.
TEST(BenchLink, ARequestSentAgainUntilAcknowledgedGetsThroughACorruptingLink) {
  PseudoTerminal pty;
  EmulatorSettings settings;
  FaultEvent corrupting;
  corrupting.kind = FaultKind::corrupt_bytes;
  corrupting.value = 0.02;  // from the first ENABLE on
  settings.faults.push_back(corrupting);
  RunningEmulator device(pty.takeMaster(), settings);
  BenchHostSession host(openSerialPort(pty.slavePath(), 115200), 0.02);
  host.handshake(2.0);
  ASSERT_EQ(host.request(SBP_ENABLE, 0.5, 0.01), SBP_ACK_ACCEPTED);
  int answered = 0, once_answered = 0;
  for (int k = 0; k < 20; ++k) {
    try {
      if (host.request(SBP_DISABLE, 0.08, 0.01) == SBP_ACK_ACCEPTED) ++answered;
    } catch (const BenchError&) {
    }
    try {
      if (host.request(SBP_DISABLE, 0.08) == SBP_ACK_ACCEPTED) ++once_answered;
    } catch (const BenchError&) {
    }
  }
  EXPECT_EQ(answered, 20);
  EXPECT_LT(once_answered, 18);  // the link does corrupt: sent once, some are lost
}

// The emulated firmware's loop shares the machine and may be held up; frames the host sent meanwhile wait in
// the link and count (as a microcontroller takes bytes in an interrupt): the watchdog does not fire on a host
// that kept sending.
TEST(BenchLink, AHeldUpEmulatorLoopDoesNotTakeItsHostForSilent) {
  EnabledSession session;
  BenchHostSession& host = session.host;
  session.device.hold_up_s = 0.15;  // longer than the 100 ms watchdog
  host.pump(0.4);                   // heartbeats every 20 ms throughout
  ASSERT_TRUE(host.latestState().has_value());
  EXPECT_EQ(host.latestState()->state.faults, 0u) << faultText(host.latestState()->state.faults);
  EXPECT_EQ(host.latestState()->state.enabled, 1);
}

TEST(BenchLink, ADeviceThatNeverAnswersFailsTheHandshakeWithTheReason) {
  PseudoTerminal pty;  // nobody serves the other end
  BenchHostSession host(openSerialPort(pty.slavePath(), 115200), 0.02);
  try {
    host.handshake(0.3);
    FAIL();
  } catch (const BenchError& e) {
    EXPECT_NE(std::string(e.what()).find("no DEVICE_INFO answer to HELLO within"), std::string::npos)
        << e.what();
  }
}

TEST(BenchLink, AConnectionRefusedOrAMissingPortNamesTheEndpoint) {
  try {
    openSerialPort("/nonexistent/ttyX", 115200);
    FAIL();
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ttyX: cannot open"), std::string::npos);
  }
  EXPECT_THROW(openSerialPort("/dev/null", 115200), LinkError);  // not a terminal
  EXPECT_THROW(openSerialPort("/dev/null", 12345), LinkError);
  int free_port = 0;
  {
    TcpListener probe(0);
    free_port = probe.port();
  }
  try {
    connectTcp("127.0.0.1", free_port, 0.5);
    FAIL();
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(free_port)), std::string::npos);
  }
}

}  // namespace
}  // namespace stylet
