/* The bench wire protocol's codec (stylet_bench_protocol.h, docs/PROTOCOL.md). */
#include "stylet_bench_protocol.h"

#include <string.h>

uint16_t sbp_crc16(const uint8_t* data, size_t size) {
  uint16_t crc = 0xFFFFu;
  size_t i;
  int bit;
  for (i = 0; i < size; ++i) {
    crc = (uint16_t)(crc ^ (uint16_t)((uint16_t)data[i] << 8));
    for (bit = 0; bit < 8; ++bit)
      crc = (uint16_t)((crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1));
  }
  return crc;
}

/* Little-endian writers and readers over a cursor. */
typedef struct {
  uint8_t* at;
} writer;

typedef struct {
  const uint8_t* at;
} reader;

static void put8(writer* w, uint8_t v) { *w->at++ = v; }
static void put16(writer* w, uint16_t v) {
  put8(w, (uint8_t)(v & 0xFFu));
  put8(w, (uint8_t)(v >> 8));
}
static void put32(writer* w, uint32_t v) {
  put16(w, (uint16_t)(v & 0xFFFFu));
  put16(w, (uint16_t)(v >> 16));
}
static void put64(writer* w, uint64_t v) {
  put32(w, (uint32_t)(v & 0xFFFFFFFFu));
  put32(w, (uint32_t)(v >> 32));
}
static void putS32(writer* w, int32_t v) { put32(w, (uint32_t)v); }

static uint8_t get8(reader* r) { return *r->at++; }
static uint16_t get16(reader* r) {
  const uint16_t low = get8(r);
  return (uint16_t)(low | (uint16_t)((uint16_t)get8(r) << 8));
}
static uint32_t get32(reader* r) {
  const uint32_t low = get16(r);
  return low | ((uint32_t)get16(r) << 16);
}
static uint64_t get64(reader* r) {
  const uint64_t low = get32(r);
  return low | ((uint64_t)get32(r) << 32);
}
static int32_t getS32(reader* r) {
  const uint32_t v = get32(r);
  /* two's complement without relying on implementation-defined conversion */
  return v <= 0x7FFFFFFFu ? (int32_t)v
                          : (int32_t)(v - 0x80000000u) - (int32_t)0x40000000 - (int32_t)0x40000000;
}

size_t sbp_encode(const sbp_frame* frame, uint8_t* out, size_t capacity) {
  writer w;
  const size_t total = SBP_HEADER_BYTES + (size_t)frame->length + SBP_CRC_BYTES;
  if (frame->length > SBP_MAX_PAYLOAD || capacity < total) return 0;
  w.at = out;
  put8(&w, SBP_SYNC_0);
  put8(&w, SBP_SYNC_1);
  put8(&w, SBP_PROTOCOL_VERSION);
  put8(&w, frame->type);
  put16(&w, frame->sequence);
  put16(&w, frame->length);
  memcpy(w.at, frame->payload, frame->length);
  w.at += frame->length;
  put16(&w, sbp_crc16(out + 2, 6u + (size_t)frame->length));
  return total;
}

void sbp_decoder_init(sbp_decoder* decoder) { memset(decoder, 0, sizeof *decoder); }

/* Drops the buffer's first `count` bytes. */
static void drop(sbp_decoder* d, size_t count) {
  memmove(d->buffer, d->buffer + count, d->fill - count);
  d->fill -= count;
}

/* Parses the buffer: a frame, an error (after which the first byte is dropped so that the scan goes on one
 * byte later), or SBP_DECODE_NONE when more bytes are needed. */
static sbp_decode_result parseBuffer(sbp_decoder* d, sbp_frame* frame) {
  size_t length, total;
  uint16_t crc;
  while (d->fill > 0) {
    if (d->buffer[0] != SBP_SYNC_0 || (d->fill >= 2 && d->buffer[1] != SBP_SYNC_1)) {
      drop(d, 1);
      ++d->discarded_bytes;
      continue;
    }
    if (d->fill < SBP_HEADER_BYTES) return SBP_DECODE_NONE;
    if (d->buffer[2] != SBP_PROTOCOL_VERSION) {
      drop(d, 1);
      ++d->version_errors;
      return SBP_DECODE_BAD_VERSION;
    }
    length = (size_t)d->buffer[6] | ((size_t)d->buffer[7] << 8);
    if (length > SBP_MAX_PAYLOAD) {
      drop(d, 1);
      ++d->length_errors;
      return SBP_DECODE_BAD_LENGTH;
    }
    total = SBP_HEADER_BYTES + length + SBP_CRC_BYTES;
    if (d->fill < total) return SBP_DECODE_NONE;
    crc = (uint16_t)((uint16_t)d->buffer[total - 2] | (uint16_t)((uint16_t)d->buffer[total - 1] << 8));
    if (crc != sbp_crc16(d->buffer + 2, 6u + length)) {
      drop(d, 1);
      ++d->crc_errors;
      return SBP_DECODE_BAD_CRC;
    }
    frame->type = d->buffer[3];
    frame->sequence = (uint16_t)((uint16_t)d->buffer[4] | (uint16_t)((uint16_t)d->buffer[5] << 8));
    frame->length = (uint16_t)length;
    memcpy(frame->payload, d->buffer + SBP_HEADER_BYTES, length);
    drop(d, total);
    ++d->frames;
    return SBP_DECODE_FRAME;
  }
  return SBP_DECODE_NONE;
}

sbp_decode_result sbp_decode(sbp_decoder* decoder, const uint8_t** data, size_t* size, sbp_frame* frame) {
  for (;;) {
    const sbp_decode_result result = parseBuffer(decoder, frame);
    if (result != SBP_DECODE_NONE) return result;
    if (*size == 0) return SBP_DECODE_NONE;
    decoder->buffer[decoder->fill++] = **data; /* fill < SBP_MAX_FRAME here: a full buffer always parses */
    ++*data;
    --*size;
  }
}

/* Messages: fixed layouts, lengths checked on reading. */
#define HELLO_BYTES 6u
#define DEVICE_INFO_BYTES 35u
#define DEVICE_INFO_BYTES_BEFORE_RATE 31u /* firmwares before the tension rate field */
#define STATE_BYTES 70u
#define STATE_BYTES_BEFORE_TIP_AGE 66u /* firmwares before the tip's age field */
#define COMMAND_BYTES 24u
#define ACK_BYTES 4u
#define HEARTBEAT_BYTES 8u

static void start(sbp_frame* frame, uint8_t type, uint16_t sequence, uint16_t length, writer* w) {
  frame->type = type;
  frame->sequence = sequence;
  frame->length = length;
  w->at = frame->payload;
}

static int opened(const sbp_frame* frame, uint8_t type, uint16_t length, reader* r) {
  if (frame->type != type || frame->length != length) return -1;
  r->at = frame->payload;
  return 0;
}

void sbp_make_hello(sbp_frame* frame, uint16_t sequence, const sbp_hello* m) {
  writer w;
  start(frame, SBP_HELLO, sequence, HELLO_BYTES, &w);
  put16(&w, m->protocol_version);
  put32(&w, m->host_session);
}

int sbp_read_hello(const sbp_frame* frame, sbp_hello* m) {
  reader r;
  if (opened(frame, SBP_HELLO, HELLO_BYTES, &r)) return -1;
  m->protocol_version = get16(&r);
  m->host_session = get32(&r);
  return 0;
}

void sbp_make_device_info(sbp_frame* frame, uint16_t sequence, const sbp_device_info* m) {
  writer w;
  start(frame, SBP_DEVICE_INFO, sequence, DEVICE_INFO_BYTES, &w);
  put16(&w, m->protocol_version);
  put32(&w, m->firmware_version);
  put32(&w, m->host_session);
  put8(&w, m->units);
  put32(&w, m->max_tension_mN);
  putS32(&w, m->max_speed_um_per_s);
  putS32(&w, m->min_speed_um_per_s);
  putS32(&w, m->max_depth_um);
  put16(&w, m->watchdog_ms);
  put16(&w, m->state_period_ms);
  put32(&w, m->max_tension_rate_mN_per_s);
}

int sbp_read_device_info(const sbp_frame* frame, sbp_device_info* m) {
  reader r;
  const int short_form = frame->type == SBP_DEVICE_INFO && frame->length == DEVICE_INFO_BYTES_BEFORE_RATE;
  if (opened(frame, SBP_DEVICE_INFO, short_form ? DEVICE_INFO_BYTES_BEFORE_RATE : DEVICE_INFO_BYTES, &r))
    return -1;
  m->protocol_version = get16(&r);
  m->firmware_version = get32(&r);
  m->host_session = get32(&r);
  m->units = get8(&r);
  m->max_tension_mN = get32(&r);
  m->max_speed_um_per_s = getS32(&r);
  m->min_speed_um_per_s = getS32(&r);
  m->max_depth_um = getS32(&r);
  m->watchdog_ms = get16(&r);
  m->state_period_ms = get16(&r);
  m->max_tension_rate_mN_per_s = short_form ? 0u : get32(&r);
  return 0;
}

void sbp_make_state(sbp_frame* frame, uint16_t sequence, const sbp_state* m) {
  writer w;
  int i;
  start(frame, SBP_STATE, sequence, STATE_BYTES, &w);
  put64(&w, m->device_time_us);
  put16(&w, m->state_counter);
  putS32(&w, m->stage_position_um);
  putS32(&w, m->stage_speed_um_per_s);
  for (i = 0; i < 3; ++i) putS32(&w, m->tension_mN[i]);
  put8(&w, m->measured);
  for (i = 0; i < 3; ++i) putS32(&w, m->tip_um[i]);
  for (i = 0; i < 3; ++i) putS32(&w, m->tip_direction_ppm[i]);
  putS32(&w, m->insertion_force_mN);
  put32(&w, m->faults);
  put8(&w, m->enabled);
  put16(&w, m->applied_command_sequence);
  put32(&w, m->tip_age_us);
}

int sbp_read_state(const sbp_frame* frame, sbp_state* m) {
  reader r;
  int i;
  const int short_form = frame->type == SBP_STATE && frame->length == STATE_BYTES_BEFORE_TIP_AGE;
  if (opened(frame, SBP_STATE, short_form ? STATE_BYTES_BEFORE_TIP_AGE : STATE_BYTES, &r)) return -1;
  m->device_time_us = get64(&r);
  m->state_counter = get16(&r);
  m->stage_position_um = getS32(&r);
  m->stage_speed_um_per_s = getS32(&r);
  for (i = 0; i < 3; ++i) m->tension_mN[i] = getS32(&r);
  m->measured = get8(&r);
  for (i = 0; i < 3; ++i) m->tip_um[i] = getS32(&r);
  for (i = 0; i < 3; ++i) m->tip_direction_ppm[i] = getS32(&r);
  m->insertion_force_mN = getS32(&r);
  m->faults = get32(&r);
  m->enabled = get8(&r);
  m->applied_command_sequence = get16(&r);
  m->tip_age_us = short_form ? 0u : get32(&r);
  if (short_form) m->measured = (uint8_t)(m->measured & ~SBP_MEASURED_TIP_AGE);
  return 0;
}

void sbp_make_command(sbp_frame* frame, uint16_t sequence, const sbp_command* m) {
  writer w;
  int i;
  start(frame, SBP_COMMAND, sequence, COMMAND_BYTES, &w);
  putS32(&w, m->insertion_speed_um_per_s);
  for (i = 0; i < 3; ++i) putS32(&w, m->tension_mN[i]);
  put64(&w, m->valid_until_us);
}

int sbp_read_command(const sbp_frame* frame, sbp_command* m) {
  reader r;
  int i;
  if (opened(frame, SBP_COMMAND, COMMAND_BYTES, &r)) return -1;
  m->insertion_speed_um_per_s = getS32(&r);
  for (i = 0; i < 3; ++i) m->tension_mN[i] = getS32(&r);
  m->valid_until_us = get64(&r);
  return 0;
}

void sbp_make_ack(sbp_frame* frame, uint16_t sequence, const sbp_ack* m) {
  writer w;
  start(frame, SBP_ACK, sequence, ACK_BYTES, &w);
  put16(&w, m->acked_sequence);
  put8(&w, m->acked_type);
  put8(&w, m->result);
}

int sbp_read_ack(const sbp_frame* frame, sbp_ack* m) {
  reader r;
  if (opened(frame, SBP_ACK, ACK_BYTES, &r)) return -1;
  m->acked_sequence = get16(&r);
  m->acked_type = get8(&r);
  m->result = get8(&r);
  return 0;
}

void sbp_make_heartbeat(sbp_frame* frame, uint16_t sequence, const sbp_heartbeat* m) {
  writer w;
  start(frame, SBP_HEARTBEAT, sequence, HEARTBEAT_BYTES, &w);
  put64(&w, m->sender_time_us);
}

int sbp_read_heartbeat(const sbp_frame* frame, sbp_heartbeat* m) {
  reader r;
  if (opened(frame, SBP_HEARTBEAT, HEARTBEAT_BYTES, &r)) return -1;
  m->sender_time_us = get64(&r);
  return 0;
}

void sbp_make_empty(sbp_frame* frame, uint8_t type, uint16_t sequence) {
  frame->type = type;
  frame->sequence = sequence;
  frame->length = 0;
}

int sbp_known_type(uint8_t type) { return type >= SBP_HELLO && type <= SBP_HEARTBEAT; }

static const char* const fault_names[8] = {"watchdog",    "e-stop",      "tension limit", "speed limit",
                                           "depth limit", "motor stall", "sensor range",  "command expired"};

static size_t append_text(char* out, size_t capacity, size_t at, const char* text) {
  while (*text != '\0') {
    if (at + 1 < capacity) out[at] = *text;
    ++at;
    ++text;
  }
  if (capacity > 0) out[at + 1 < capacity ? at : capacity - 1] = '\0';
  return at;
}

size_t sbp_describe_faults(uint32_t faults, char* out, size_t capacity) {
  static const char hex[] = "0123456789abcdef";
  size_t at = 0;
  uint32_t bit;
  uint32_t unknown = faults & ~0xFFu;
  if (capacity > 0) out[0] = '\0';
  if (faults == 0) return append_text(out, capacity, 0, "none");
  for (bit = 0; bit < 8; ++bit) {
    if ((faults & (1u << bit)) == 0) continue;
    if (at > 0) at = append_text(out, capacity, at, ", ");
    at = append_text(out, capacity, at, fault_names[bit]);
  }
  if (unknown != 0) {
    char text[20] = "unknown 0x";
    int digit;
    size_t n = 10;
    for (digit = 7; digit >= 0; --digit) text[n++] = hex[(unknown >> (4 * digit)) & 0xFu];
    text[n] = '\0';
    if (at > 0) at = append_text(out, capacity, at, ", ");
    at = append_text(out, capacity, at, text);
  }
  return at;
}
