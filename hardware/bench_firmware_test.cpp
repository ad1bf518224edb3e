#include "hardware/bench_firmware.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stylet {
namespace {

class RecordingActuators final : public BenchActuators {
 public:
  void apply(const ActuatorSetpoint& s, std::uint64_t) override {
    setpoint = s;
    ++applied;
  }
  void safeStop(std::uint64_t) override {
    setpoint = ActuatorSetpoint{};
    ++safe_stops;
  }
  ActuatorReadings read() override { return readings; }
  ActuatorSetpoint setpoint;
  ActuatorReadings readings;
  int applied = 0, safe_stops = 0;
};

// The firmware with a host that records every frame it sends.
class FirmwareTest : public ::testing::Test {
 protected:
  FirmwareTest()
      : firmware(
            device, actuators, [this](const std::uint8_t* b, std::size_t n) { collect(b, n); },
            [this](std::uint64_t, const std::string& e) { events.push_back(e); }) {
    sbp_decoder_init(&decoder);
  }
  void collect(const std::uint8_t* bytes, std::size_t size) {
    sbp_frame frame;
    while (sbp_decode(&decoder, &bytes, &size, &frame) != SBP_DECODE_NONE) received.push_back(frame);
  }
  void deliver(const sbp_frame& frame, std::uint64_t now_us) {
    std::uint8_t bytes[SBP_MAX_FRAME];
    const std::size_t n = sbp_encode(&frame, bytes, sizeof(bytes));
    firmware.receive(bytes, n, now_us);
  }
  std::uint8_t request(std::uint8_t type, std::uint64_t now_us) {
    sbp_frame frame;
    sbp_make_empty(&frame, type, next_sequence++);
    return lastAckFor(frame, now_us);
  }
  std::uint8_t lastAckFor(const sbp_frame& frame, std::uint64_t now_us) {
    deliver(frame, now_us);
    sbp_ack ack{};
    EXPECT_FALSE(received.empty());
    EXPECT_EQ(sbp_read_ack(&received.back(), &ack), 0);
    EXPECT_EQ(ack.acked_sequence, frame.sequence);
    EXPECT_EQ(ack.acked_type, frame.type);
    return ack.result;
  }
  std::uint8_t command(std::int32_t tension_mN, std::uint64_t now_us, std::uint64_t valid_until_us,
                       std::uint16_t sequence) {
    sbp_command c{};
    c.insertion_speed_um_per_s = 1000;
    c.tension_mN[1] = tension_mN;
    c.valid_until_us = valid_until_us;
    sbp_frame frame;
    sbp_make_command(&frame, sequence, &c);
    return lastAckFor(frame, now_us);
  }
  sbp_state lastState() {
    for (auto it = received.rbegin(); it != received.rend(); ++it) {
      sbp_state s{};
      if (sbp_read_state(&*it, &s) == 0) return s;
    }
    ADD_FAILURE() << "no STATE received";
    return {};
  }

  BenchDeviceDescription device;
  RecordingActuators actuators;
  std::vector<std::string> events;
  sbp_decoder decoder{};
  std::vector<sbp_frame> received;
  BenchFirmware firmware;
  std::uint16_t next_sequence = 1;
};

TEST_F(FirmwareTest, AnswersHelloWithItsVersionsLimitsAndTheEchoedSession) {
  sbp_frame hello;
  const sbp_hello message{SBP_PROTOCOL_VERSION, 0xC0FFEEu};
  sbp_make_hello(&hello, 1, &message);
  deliver(hello, 10);
  sbp_device_info info{};
  ASSERT_EQ(received.size(), 1u);
  ASSERT_EQ(sbp_read_device_info(&received[0], &info), 0);
  EXPECT_EQ(info.host_session, 0xC0FFEEu);
  EXPECT_EQ(info.protocol_version, SBP_PROTOCOL_VERSION);
  EXPECT_EQ(info.units, 1);
  EXPECT_EQ(info.max_tension_mN, device.max_tension_mN);
  EXPECT_EQ(info.watchdog_ms, 100);
}

TEST_F(FirmwareTest, AppliesACommandOnlyWhenEnabledAndNeverTwice) {
  EXPECT_EQ(command(2000, 1000, 60000, 5), SBP_ACK_REFUSED_DISABLED);
  EXPECT_EQ(request(SBP_ENABLE, 2000), SBP_ACK_ACCEPTED);
  EXPECT_EQ(command(2000, 3000, 60000, 6), SBP_ACK_ACCEPTED);
  EXPECT_EQ(actuators.setpoint.tension_mN[1], 2000);
  EXPECT_EQ(command(3000, 4000, 60000, 6), SBP_ACK_REFUSED_STALE);  // the same sequence again
  EXPECT_EQ(command(3000, 4000, 60000, 4), SBP_ACK_REFUSED_STALE);  // an older one
  EXPECT_EQ(actuators.applied, 1);
  EXPECT_EQ(actuators.setpoint.tension_mN[1], 2000);
  EXPECT_EQ(command(3000, 5000, 4000, 7), SBP_ACK_REFUSED_STALE);  // already expired
  EXPECT_EQ(command(20000, 5000, 60000, 8), SBP_ACK_REFUSED_LIMIT);
  EXPECT_EQ(command(-1, 5000, 60000, 9), SBP_ACK_REFUSED_LIMIT);
  EXPECT_EQ(command(2500, 5000, 60000, 10), SBP_ACK_ACCEPTED);
  EXPECT_EQ(firmware.commandsApplied(), 2u);
  firmware.tick(6000);
  EXPECT_EQ(lastState().applied_command_sequence, 10);
}

TEST_F(FirmwareTest, SequenceNumbersWrapAround) {
  request(SBP_ENABLE, 0);
  EXPECT_EQ(command(1000, 10, 90000, 65535), SBP_ACK_ACCEPTED);
  EXPECT_EQ(command(1000, 20, 90000, 0), SBP_ACK_ACCEPTED);
  EXPECT_EQ(command(1000, 30, 90000, 65534), SBP_ACK_REFUSED_STALE);
}

TEST_F(FirmwareTest, TheWatchdogReleasesAndLatchesUntilRearmed) {
  request(SBP_ENABLE, 0);
  command(4000, 1000, 10'000'000, 2);
  firmware.tick(100'000);
  EXPECT_TRUE(firmware.enabled());
  const int stops = actuators.safe_stops;
  firmware.tick(101'500);  // 100.5 ms after the last frame
  EXPECT_FALSE(firmware.enabled());
  EXPECT_EQ(firmware.faults(), SBP_FAULT_WATCHDOG);
  EXPECT_GT(actuators.safe_stops, stops);
  EXPECT_EQ(actuators.setpoint.tension_mN[1], 0);
  ASSERT_FALSE(events.empty());
  EXPECT_NE(events.back().find("watchdog latched"), std::string::npos) << events.back();
  EXPECT_EQ(request(SBP_ENABLE, 102'000), SBP_ACK_REFUSED_FAULT);
  EXPECT_EQ(command(1000, 102'000, 900'000, 3), SBP_ACK_REFUSED_FAULT);
  firmware.tick(110'000);
  EXPECT_EQ(lastState().faults, SBP_FAULT_WATCHDOG);
  EXPECT_EQ(request(SBP_REARM, 111'000), SBP_ACK_ACCEPTED);
  EXPECT_EQ(firmware.faults(), 0u);
  EXPECT_EQ(request(SBP_ENABLE, 112'000), SBP_ACK_ACCEPTED);
}

TEST_F(FirmwareTest, ACommandValidFurtherAheadThanTheBoundIsRefused) {
  request(SBP_ENABLE, 0);
  // Valid forever (what a host that forgot to stamp sends) or for a minute: it would be held that long.
  EXPECT_EQ(command(4000, 1000, ~std::uint64_t{0}, 2), SBP_ACK_REFUSED_LIMIT);
  EXPECT_EQ(command(4000, 1000, 1000 + 60'000'000, 3), SBP_ACK_REFUSED_LIMIT);
  EXPECT_EQ(command(4000, 1000, 1000 + SBP_MAX_COMMAND_VALIDITY_US + 1, 4), SBP_ACK_REFUSED_LIMIT);
  EXPECT_EQ(actuators.applied, 0);
  EXPECT_EQ(command(4000, 1000, 1000 + SBP_MAX_COMMAND_VALIDITY_US, 5), SBP_ACK_ACCEPTED);
  EXPECT_EQ(actuators.setpoint.tension_mN[1], 4000);
}

TEST_F(FirmwareTest, AnExpiredCommandStopsAndLatches) {
  request(SBP_ENABLE, 0);
  command(4000, 1000, 50'000, 2);
  sbp_frame beat;
  const sbp_heartbeat message{0};
  sbp_make_heartbeat(&beat, 50, &message);
  deliver(beat, 49'000);  // the host is alive, but sends no new command
  firmware.tick(49'500);
  EXPECT_TRUE(firmware.enabled());
  firmware.tick(50'500);
  EXPECT_EQ(firmware.faults(), SBP_FAULT_COMMAND_EXPIRED);
  EXPECT_EQ(actuators.setpoint.tension_mN[1], 0);
}

TEST_F(FirmwareTest, EstopLatchesAndActuatorFaultsLatch) {
  request(SBP_ENABLE, 0);
  EXPECT_EQ(request(SBP_ESTOP, 10), SBP_ACK_ACCEPTED);
  EXPECT_EQ(firmware.faults(), SBP_FAULT_ESTOP);
  EXPECT_FALSE(firmware.enabled());
  request(SBP_REARM, 20);
  request(SBP_ENABLE, 30);
  actuators.readings.faults = SBP_FAULT_MOTOR_STALL;
  firmware.tick(40);
  EXPECT_EQ(firmware.faults(), SBP_FAULT_MOTOR_STALL);
  actuators.readings.faults = 0;
  actuators.readings.tension_mN[2] = 10'001;
  request(SBP_REARM, 50);
  firmware.tick(60);
  EXPECT_EQ(firmware.faults(), SBP_FAULT_TENSION_LIMIT);
}

TEST_F(FirmwareTest, SendsStateEveryPeriodAndRepeatsItWhenFrozen) {
  for (std::uint64_t t = 0; t <= 20'000; t += 1000) firmware.tick(t);
  ASSERT_EQ(received.size(), 5u);  // 0, 5, 10, 15, 20 ms
  sbp_state s{};
  ASSERT_EQ(sbp_read_state(&received[4], &s), 0);
  EXPECT_EQ(s.state_counter, 5);
  EXPECT_EQ(s.device_time_us, 20'000u);
  firmware.freezeState(true);
  firmware.tick(25'000);
  firmware.tick(30'000);
  ASSERT_EQ(received.size(), 7u);
  EXPECT_EQ(lastState().state_counter, 5);
  EXPECT_EQ(lastState().device_time_us, 20'000u);
}

TEST_F(FirmwareTest, ALateTickKeepsTheStateGridsPhase) {
  firmware.tick(0);
  firmware.tick(12'000);  // late: the 5 ms slot is gone; the 10 ms one goes out now, stamped 10 ms
  EXPECT_EQ(firmware.nextStateDueUs(), 15'000u);
  EXPECT_EQ(received.size(), 2u);
  EXPECT_EQ(lastState().device_time_us, 10'000u);
  firmware.tick(15'000);
  EXPECT_EQ(lastState().device_time_us, 15'000u);
}

// STATE says how old its tip is, from the slot it is stamped with, on the clock as it runs: a clock fault
// moves the STATE's time, not the age.
TEST_F(FirmwareTest, TheStateSaysHowLongAgoTheTrackerAcquiredItsTip) {
  actuators.readings.measured = SBP_MEASURED_TIP | SBP_MEASURED_TIP_AGE;
  actuators.readings.tip_acquired_us = 3'000;
  firmware.tick(0);
  EXPECT_EQ(lastState().tip_age_us, 0u);  // acquired after the slot: no negative age
  firmware.tick(12'000);                  // the 10 ms slot, sent late
  EXPECT_EQ(lastState().tip_age_us, 7'000u);
  EXPECT_EQ(lastState().measured, SBP_MEASURED_TIP | SBP_MEASURED_TIP_AGE);
  firmware.distortClock(false, 1'000'000);
  firmware.tick(15'000);
  EXPECT_EQ(lastState().device_time_us, 1'015'000u);
  EXPECT_EQ(lastState().tip_age_us, 12'000u);
  actuators.readings.measured = SBP_MEASURED_TIP;  // an actuator side that does not know: no age said
  firmware.tick(20'000);
  EXPECT_EQ(lastState().tip_age_us, 0u);
  EXPECT_EQ(lastState().measured, SBP_MEASURED_TIP);
}

TEST_F(FirmwareTest, ANewSessionWhileEnabledStopsTheActuators) {
  request(SBP_ENABLE, 0);
  command(3000, 10, 90'000, 2);
  sbp_frame hello;
  const sbp_hello message{SBP_PROTOCOL_VERSION, 7};
  sbp_make_hello(&hello, 3, &message);
  deliver(hello, 20);
  EXPECT_FALSE(firmware.enabled());
  EXPECT_EQ(actuators.setpoint.tension_mN[1], 0);
  EXPECT_EQ(firmware.faults(), 0u);
}

}  // namespace
}  // namespace stylet
