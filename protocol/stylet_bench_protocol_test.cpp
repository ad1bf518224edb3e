#include "stylet_bench_protocol.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

std::vector<std::uint8_t> bytesOf(const sbp_frame& frame) {
  std::vector<std::uint8_t> bytes(SBP_MAX_FRAME);
  bytes.resize(sbp_encode(&frame, bytes.data(), bytes.size()));
  return bytes;
}

// Every result the decoder gives for a byte stream, and the frames among them.
struct Decoded {
  std::vector<sbp_decode_result> results;
  std::vector<sbp_frame> frames;
};

Decoded decodeAll(const std::vector<std::uint8_t>& stream, sbp_decoder& decoder) {
  Decoded out;
  const std::uint8_t* data = stream.data();
  std::size_t size = stream.size();
  sbp_frame frame;
  for (sbp_decode_result r; (r = sbp_decode(&decoder, &data, &size, &frame)) != SBP_DECODE_NONE;) {
    out.results.push_back(r);
    if (r == SBP_DECODE_FRAME) out.frames.push_back(frame);
  }
  return out;
}

Decoded decodeAll(const std::vector<std::uint8_t>& stream) {
  sbp_decoder decoder;
  sbp_decoder_init(&decoder);
  return decodeAll(stream, decoder);
}

sbp_state sampleState() {
  sbp_state s{};
  s.device_time_us = 0x0123456789ABCDEFull;
  s.state_counter = 65535;
  s.stage_position_um = -1234567;
  s.stage_speed_um_per_s = 20000;
  s.tension_mN[0] = 7000;
  s.tension_mN[1] = -3;
  s.tension_mN[2] = 2147483647;
  s.measured = SBP_MEASURED_TIP | SBP_MEASURED_FORCE | SBP_MEASURED_TIP_AGE;
  s.tip_direction_ppm[0] = -1000000;
  s.tip_direction_ppm[1] = 123456;
  s.tip_direction_ppm[2] = 2147483647;
  s.insertion_force_mN = -35000;
  s.tip_um[0] = -2147483647 - 1;
  s.tip_um[1] = 25000;
  s.tip_um[2] = 180000;
  s.faults = SBP_FAULT_WATCHDOG | SBP_FAULT_MOTOR_STALL;
  s.enabled = 1;
  s.applied_command_sequence = 4321;
  s.tip_age_us = 4000000001u;
  return s;
}

TEST(BenchProtocol, CrcIsCcittFalse) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(sbp_crc16(check, sizeof check), 0x29B1);  // the standard check value of CRC-16/CCITT-FALSE
}

TEST(BenchProtocol, EveryMessageRoundTrips) {
  sbp_frame frame;
  const sbp_state state = sampleState();
  sbp_make_state(&frame, 7, &state);
  auto decoded = decodeAll(bytesOf(frame));
  ASSERT_EQ(decoded.frames.size(), 1u);
  EXPECT_EQ(decoded.frames[0].sequence, 7);
  sbp_state back{};
  ASSERT_EQ(sbp_read_state(&decoded.frames[0], &back), 0);
  EXPECT_EQ(back.device_time_us, state.device_time_us);
  EXPECT_EQ(back.state_counter, state.state_counter);
  EXPECT_EQ(back.stage_position_um, state.stage_position_um);
  EXPECT_EQ(back.stage_speed_um_per_s, state.stage_speed_um_per_s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.tension_mN[i], state.tension_mN[i]);
    EXPECT_EQ(back.tip_um[i], state.tip_um[i]);
    EXPECT_EQ(back.tip_direction_ppm[i], state.tip_direction_ppm[i]);
  }
  EXPECT_EQ(back.measured, SBP_MEASURED_TIP | SBP_MEASURED_FORCE | SBP_MEASURED_TIP_AGE);
  EXPECT_EQ(back.insertion_force_mN, state.insertion_force_mN);
  EXPECT_EQ(back.faults, state.faults);
  EXPECT_EQ(back.enabled, 1);
  EXPECT_EQ(back.applied_command_sequence, state.applied_command_sequence);
  EXPECT_EQ(back.tip_age_us, 4000000001u);
  // A firmware of before the tip's age sends 66 bytes: read, the age not said (its bit cleared, whatever
  // the byte held), every other field as sent.
  sbp_frame state_short_form = frame;
  state_short_form.length = 66;
  sbp_state state_short_back{};
  state_short_back.tip_age_us = 1;
  ASSERT_EQ(sbp_read_state(&decodeAll(bytesOf(state_short_form)).frames.at(0), &state_short_back), 0);
  EXPECT_EQ(state_short_back.tip_age_us, 0u);
  EXPECT_EQ(state_short_back.measured, SBP_MEASURED_TIP | SBP_MEASURED_FORCE);
  EXPECT_EQ(state_short_back.applied_command_sequence, state.applied_command_sequence);
  state_short_form.length = 68;  // neither form
  EXPECT_EQ(sbp_read_state(&decodeAll(bytesOf(state_short_form)).frames.at(0), &state_short_back), -1);

  const sbp_command command{-1000, {0, 3500, 7000}, 123456789012ull};
  sbp_make_command(&frame, 65535, &command);
  decoded = decodeAll(bytesOf(frame));
  sbp_command command_back{};
  ASSERT_EQ(sbp_read_command(&decoded.frames.at(0), &command_back), 0);
  EXPECT_EQ(command_back.insertion_speed_um_per_s, -1000);
  EXPECT_EQ(command_back.tension_mN[2], 7000);
  EXPECT_EQ(command_back.valid_until_us, 123456789012ull);

  const sbp_device_info info{
      SBP_PROTOCOL_VERSION, 0x010203, 77, 1, 7000, 24000, -5000, 300000, 100, 10, 150000};
  sbp_make_device_info(&frame, 1, &info);
  decoded = decodeAll(bytesOf(frame));
  sbp_device_info info_back{};
  ASSERT_EQ(sbp_read_device_info(&decoded.frames.at(0), &info_back), 0);
  EXPECT_EQ(info_back.firmware_version, 0x010203u);
  EXPECT_EQ(info_back.host_session, 77u);
  EXPECT_EQ(info_back.min_speed_um_per_s, -5000);
  EXPECT_EQ(info_back.watchdog_ms, 100);
  EXPECT_EQ(info_back.max_tension_rate_mN_per_s, 150000u);
  // A firmware of before the rate field sends 31 bytes: read, the rate not said.
  sbp_frame short_form = frame;
  sbp_make_device_info(&short_form, 1, &info);
  short_form.length = 31;
  sbp_device_info short_back{};
  short_back.max_tension_rate_mN_per_s = 1;
  ASSERT_EQ(sbp_read_device_info(&decodeAll(bytesOf(short_form)).frames.at(0), &short_back), 0);
  EXPECT_EQ(short_back.max_tension_rate_mN_per_s, 0u);
  EXPECT_EQ(short_back.state_period_ms, 10);
  short_form.length = 33;  // neither form
  EXPECT_EQ(sbp_read_device_info(&decodeAll(bytesOf(short_form)).frames.at(0), &short_back), -1);

  const sbp_hello hello{SBP_PROTOCOL_VERSION, 0xDEADBEEF};
  sbp_make_hello(&frame, 2, &hello);
  sbp_hello hello_back{};
  ASSERT_EQ(sbp_read_hello(&decodeAll(bytesOf(frame)).frames.at(0), &hello_back), 0);
  EXPECT_EQ(hello_back.host_session, 0xDEADBEEFu);

  const sbp_ack ack{4321, SBP_COMMAND, SBP_ACK_REFUSED_FAULT};
  sbp_make_ack(&frame, 3, &ack);
  sbp_ack ack_back{};
  ASSERT_EQ(sbp_read_ack(&decodeAll(bytesOf(frame)).frames.at(0), &ack_back), 0);
  EXPECT_EQ(ack_back.acked_sequence, 4321);
  EXPECT_EQ(ack_back.result, SBP_ACK_REFUSED_FAULT);

  const sbp_heartbeat beat{99};
  sbp_make_heartbeat(&frame, 4, &beat);
  sbp_heartbeat beat_back{};
  ASSERT_EQ(sbp_read_heartbeat(&decodeAll(bytesOf(frame)).frames.at(0), &beat_back), 0);
  EXPECT_EQ(beat_back.sender_time_us, 99u);

  for (const std::uint8_t type : {SBP_ENABLE, SBP_DISABLE, SBP_ESTOP, SBP_REARM}) {
    sbp_make_empty(&frame, type, 5);
    decoded = decodeAll(bytesOf(frame));
    ASSERT_EQ(decoded.frames.size(), 1u);
    EXPECT_EQ(decoded.frames[0].type, type);
    EXPECT_EQ(decoded.frames[0].length, 0);
  }
}

TEST(BenchProtocol, AMessageOfTheWrongTypeOrLengthIsNotRead) {
  sbp_frame frame;
  const sbp_heartbeat beat{1};
  sbp_make_heartbeat(&frame, 1, &beat);
  sbp_state state;
  EXPECT_EQ(sbp_read_state(&frame, &state), -1);
  frame.length = 7;
  sbp_heartbeat back;
  EXPECT_EQ(sbp_read_heartbeat(&frame, &back), -1);
  EXPECT_TRUE(sbp_known_type(SBP_HEARTBEAT));
  EXPECT_FALSE(sbp_known_type(0));
  EXPECT_FALSE(sbp_known_type(11));
}

// A good frame after each kind of damage: the damage is reported and the good frame still arrives.
std::vector<std::uint8_t> goodFrame() {
  sbp_frame frame;
  const sbp_state state = sampleState();
  sbp_make_state(&frame, 42, &state);
  return bytesOf(frame);
}

void expectRecovers(std::vector<std::uint8_t> damage, sbp_decode_result expected_error) {
  const std::vector<std::uint8_t> good = goodFrame();
  damage.insert(damage.end(), good.begin(), good.end());
  const Decoded decoded = decodeAll(damage);
  ASSERT_FALSE(decoded.frames.empty());
  EXPECT_EQ(decoded.frames.back().sequence, 42);
  if (expected_error != SBP_DECODE_NONE) {  // NONE: any errors on the way (a false sync reads as a header)
    ASSERT_FALSE(decoded.results.empty());
    EXPECT_EQ(decoded.results.front(), expected_error);
  }
}

TEST(BenchProtocol, MalformedFramesAreRejectedAndTheStreamResynchronises) {
  std::vector<std::uint8_t> corrupt = goodFrame();
  corrupt[12] ^= 0x10;  // a payload bit flipped
  expectRecovers(corrupt, SBP_DECODE_BAD_CRC);
  std::vector<std::uint8_t> truncated = goodFrame();
  truncated.resize(truncated.size() - 5);  // cut off: the next frame's bytes fail its CRC, then resync
  expectRecovers(truncated, SBP_DECODE_BAD_CRC);
  std::vector<std::uint8_t> long_length = goodFrame();
  long_length[6] = 200;  // more than SBP_MAX_PAYLOAD
  expectRecovers(long_length, SBP_DECODE_BAD_LENGTH);
  std::vector<std::uint8_t> old_version = goodFrame();
  old_version[2] = 0;  // protocol version 0
  expectRecovers(old_version, SBP_DECODE_BAD_VERSION);
  expectRecovers({0x00, 0xA5, 0x11, 0xA5, 0xA5, 0x5A}, SBP_DECODE_NONE);  // garbage and false syncs
  // An unknown type is a valid frame the reader ignores.
  sbp_frame frame;
  sbp_make_empty(&frame, 200, 9);
  const std::vector<std::uint8_t> unknown = bytesOf(frame);
  const Decoded decoded = decodeAll(unknown);
  ASSERT_EQ(decoded.frames.size(), 1u);
  EXPECT_FALSE(sbp_known_type(decoded.frames[0].type));
}

TEST(BenchProtocol, FramesSplitAcrossReadsAreReassembled) {
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 5; ++i) {
    const auto good = goodFrame();
    stream.insert(stream.end(), good.begin(), good.end());
  }
  sbp_decoder decoder;
  sbp_decoder_init(&decoder);
  int frames = 0;
  for (std::size_t offset = 0; offset < stream.size(); offset += 3) {  // three bytes a read
    const std::vector<std::uint8_t> piece(
        stream.begin() + static_cast<long>(offset),
        stream.begin() + static_cast<long>(std::min(offset + 3, stream.size())));
    frames += static_cast<int>(decodeAll(piece, decoder).frames.size());
  }
  EXPECT_EQ(frames, 5);
}

// Random frames with random damage: no crash, every undamaged frame arrives in order, and no damaged frame is
// ever delivered as good (a CRC collision on random damage is possible in principle; none in this seed).
TEST(BenchProtocol, RandomisedStreamsNeverDeliverDamagedFrames) {
  std::mt19937 random(11);
  std::uniform_int_distribution<int> byte(0, 255), kind(0, 9);
  std::vector<std::uint8_t> stream;
  std::vector<std::uint16_t> intact;
  constexpr int kFrames = 20000;
  for (int i = 0; i < kFrames; ++i) {
    sbp_frame frame;
    const sbp_command command{
        byte(random), {byte(random), byte(random), byte(random)}, static_cast<std::uint64_t>(i)};
    sbp_make_command(&frame, static_cast<std::uint16_t>(i), &command);
    std::vector<std::uint8_t> bytes = bytesOf(frame);
    const int damage = kind(random);
    if (damage == 0)
      bytes[static_cast<std::size_t>(byte(random)) % bytes.size()] ^=
          static_cast<std::uint8_t>(1 + byte(random) % 255);
    if (damage == 1) bytes.resize(static_cast<std::size_t>(byte(random)) % bytes.size());
    if (damage == 2)
      bytes.insert(bytes.begin(), static_cast<std::size_t>(1 + byte(random) % 8),
                   static_cast<std::uint8_t>(byte(random)));
    if (damage >= 3) intact.push_back(static_cast<std::uint16_t>(i));
    stream.insert(stream.end(), bytes.begin(), bytes.end());
  }
  const Decoded decoded = decodeAll(stream);
  int previous = -1;
  for (const sbp_frame& frame : decoded.frames) {
    sbp_command command;
    ASSERT_EQ(sbp_read_command(&frame, &command), 0);
    ASSERT_EQ(command.valid_until_us, frame.sequence);      // the frame is the one that was sent
    ASSERT_GT(static_cast<int>(frame.sequence), previous);  // in order, none twice
    previous = frame.sequence;
  }
  // Every intact frame arrives unless the damaged bytes just before it swallowed its sync (at most one each).
  EXPECT_GE(decoded.frames.size(), intact.size() * 95 / 100);
  EXPECT_LE(decoded.frames.size(), static_cast<std::size_t>(kFrames));
}

}  // namespace

TEST(BenchProtocol, FaultWordsAreNamed) {
  char text[128];
  EXPECT_EQ(sbp_describe_faults(0, text, sizeof(text)), 4u);
  EXPECT_STREQ(text, "none");
  sbp_describe_faults(SBP_FAULT_WATCHDOG | SBP_FAULT_MOTOR_STALL, text, sizeof(text));
  EXPECT_STREQ(text, "watchdog, motor stall");
  sbp_describe_faults(SBP_FAULT_COMMAND_EXPIRED | 0x100u, text, sizeof(text));
  EXPECT_STREQ(text, "command expired, unknown 0x00000100");
  char small[6];
  const size_t needed = sbp_describe_faults(SBP_FAULT_ESTOP | SBP_FAULT_SENSOR, small, sizeof(small));
  EXPECT_EQ(needed, std::string("e-stop, sensor range").size());
  EXPECT_STREQ(small, "e-sto");
}
