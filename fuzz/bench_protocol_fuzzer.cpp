// libFuzzer target: any bytes as a stream from the bench (protocol/stylet_bench_protocol.h). The decoder
// must take every byte, report errors and deliver only frames with a good CRC; reading any frame as any
// message must be safe.

#include <cstdint>
#include <cstdlib>

#include "stylet_bench_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sbp_decoder decoder;
  sbp_decoder_init(&decoder);
  sbp_frame frame;
  std::size_t left = size;
  for (sbp_decode_result r; (r = sbp_decode(&decoder, &data, &left, &frame)) != SBP_DECODE_NONE;) {
    if (r != SBP_DECODE_FRAME) continue;
    if (frame.length > SBP_MAX_PAYLOAD) std::abort();
    sbp_state state;
    sbp_command command;
    sbp_device_info info;
    sbp_hello hello;
    sbp_ack ack;
    sbp_heartbeat beat;
    (void)sbp_read_state(&frame, &state);
    (void)sbp_read_command(&frame, &command);
    (void)sbp_read_device_info(&frame, &info);
    (void)sbp_read_hello(&frame, &hello);
    (void)sbp_read_ack(&frame, &ack);
    (void)sbp_read_heartbeat(&frame, &beat);
    uint8_t bytes[SBP_MAX_FRAME];
    if (sbp_encode(&frame, bytes, sizeof bytes) != SBP_HEADER_BYTES + frame.length + SBP_CRC_BYTES)
      std::abort();
  }
  if (left != 0 || decoder.fill >= SBP_MAX_FRAME) std::abort();
  return 0;
}
