/* The wire protocol between the host's bench driver and the bench's microcontroller (docs/PROTOCOL.md).
 * Portable C99: no allocation, no OS calls, no floating point; a firmware can compile this file as it is.
 * Frames: 0xA5 0x5A, version, type, sequence (u16), payload length (u16), payload, CRC-16/CCITT-FALSE (u16)
 * over version..payload. Integers little-endian; units micrometres, millinewtons, microseconds. */
#ifndef STYLET_BENCH_PROTOCOL_H
#define STYLET_BENCH_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SBP_PROTOCOL_VERSION 1u
#define SBP_SYNC_0 0xA5u
#define SBP_SYNC_1 0x5Au
#define SBP_HEADER_BYTES 8u
#define SBP_CRC_BYTES 2u
#define SBP_MAX_PAYLOAD 96u
#define SBP_MAX_FRAME (SBP_HEADER_BYTES + SBP_MAX_PAYLOAD + SBP_CRC_BYTES)

typedef enum {
  SBP_HELLO = 1,       /* host -> device: start of a session */
  SBP_DEVICE_INFO = 2, /* device -> host: versions, units, limits (the handshake's answer) */
  SBP_STATE = 3,       /* device -> host: periodic state */
  SBP_COMMAND = 4,     /* host -> device: insertion speed and three tensions, acknowledged */
  SBP_ENABLE = 5,      /* host -> device: power the actuators (acknowledged) */
  SBP_DISABLE = 6,     /* host -> device: tensions released, stage stopped, actuators off (acknowledged) */
  SBP_ESTOP = 7,       /* host -> device: as DISABLE, and a fault latched until REARM (acknowledged) */
  SBP_REARM = 8,       /* host -> device: clear latched faults (acknowledged) */
  SBP_ACK = 9,         /* device -> host: a command's sequence number and its result */
  SBP_HEARTBEAT = 10   /* both ways */
} sbp_type;

/* Fault bits of SBP_STATE.faults; any set bit means the device is in its safe state. */
#define SBP_FAULT_WATCHDOG 0x0001u      /* no frame from the host for the watchdog period */
#define SBP_FAULT_ESTOP 0x0002u         /* e-stop received or pressed */
#define SBP_FAULT_TENSION_LIMIT 0x0004u /* a commanded or measured tension beyond the device's limit */
#define SBP_FAULT_SPEED_LIMIT 0x0008u
#define SBP_FAULT_DEPTH_LIMIT 0x0010u
#define SBP_FAULT_MOTOR_STALL 0x0020u
#define SBP_FAULT_SENSOR 0x0040u          /* a load cell or encoder reading out of range */
#define SBP_FAULT_COMMAND_EXPIRED 0x0080u /* the last command's valid_until passed */
/* The furthest ahead of the device's clock a COMMAND's valid_until_us may lie; a command valid longer would
   be held that long after its host is gone, so the device refuses it (SBP_ACK_REFUSED_LIMIT). */
#define SBP_MAX_COMMAND_VALIDITY_US 2000000u

/* Bits of SBP_STATE.measured. */
#define SBP_MEASURED_TIP 0x01u   /* tip_um and tip_direction_ppm hold the bench tracker's tip */
#define SBP_MEASURED_FORCE 0x02u /* insertion_force_mN holds the stage load cell's reading */
/* tip_age_us says how old the tip is (added in stylet 0.17; a firmware of before never sets it). */
#define SBP_MEASURED_TIP_AGE 0x04u

/* Results in SBP_ACK.result. */
#define SBP_ACK_ACCEPTED 0u
#define SBP_ACK_REFUSED_DISABLED 1u /* a command while the actuators are off */
#define SBP_ACK_REFUSED_FAULT 2u    /* a command while a fault is latched */
#define SBP_ACK_REFUSED_LIMIT 3u    /* beyond the device's limits (values, or a validity too far ahead) */
#define SBP_ACK_REFUSED_STALE 4u    /* sequence not newer than the last applied, or already expired */

typedef struct {
  uint8_t type;
  uint16_t sequence;
  uint16_t length; /* payload bytes, <= SBP_MAX_PAYLOAD */
  uint8_t payload[SBP_MAX_PAYLOAD];
} sbp_frame;

/* CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final xor. */
uint16_t sbp_crc16(const uint8_t* data, size_t size);

/* Writes the frame's bytes; returns how many (SBP_HEADER_BYTES + length + 2), or 0 when the payload is too
 * long or `capacity` too small. */
size_t sbp_encode(const sbp_frame* frame, uint8_t* out, size_t capacity);

typedef enum {
  SBP_DECODE_NONE = 0,   /* all input used, no frame complete */
  SBP_DECODE_FRAME,      /* `frame` holds a frame with a good CRC */
  SBP_DECODE_BAD_CRC,    /* a frame failed its CRC; the decoder resynchronised */
  SBP_DECODE_BAD_LENGTH, /* a header announced more than SBP_MAX_PAYLOAD bytes; resynchronised */
  SBP_DECODE_BAD_VERSION /* a header of another protocol version; resynchronised */
} sbp_decode_result;

typedef struct {
  uint8_t buffer[SBP_MAX_FRAME];
  size_t fill;
  uint32_t frames, crc_errors, length_errors, version_errors, discarded_bytes;
} sbp_decoder;

void sbp_decoder_init(sbp_decoder* decoder);

/* Takes bytes from *data (advancing it and decreasing *size) until a frame is complete or an error is found,
 * and says which. Call it again until it returns SBP_DECODE_NONE: bytes after an error are scanned again for
 * the next frame, so garbage, cut-off frames and corrupt bytes cost at most the frames they touch. */
sbp_decode_result sbp_decode(sbp_decoder* decoder, const uint8_t** data, size_t* size, sbp_frame* frame);

/* Messages. Each make_* fills a frame (type, sequence, payload); each read_* checks the type and length and
 * returns 0, or -1 for a frame that is not that message. */
typedef struct {
  uint16_t protocol_version;
  uint32_t host_session; /* chosen by the host; the device echoes it in DEVICE_INFO */
} sbp_hello;

typedef struct {
  uint16_t protocol_version;
  uint32_t firmware_version; /* major << 16 | minor << 8 | patch */
  uint32_t host_session;
  uint8_t units; /* 1: micrometres, millinewtons, microseconds */
  uint32_t max_tension_mN;
  int32_t max_speed_um_per_s;
  int32_t min_speed_um_per_s;
  int32_t max_depth_um;
  uint16_t watchdog_ms; /* no frame from the host for this long: safe state, SBP_FAULT_WATCHDOG latched */
  uint16_t state_period_ms;
  /* The fastest change of a tension the device's tension loops follow; 0: not said. Appended in stylet 0.13:
   * a firmware of before sends the 31-byte form without it, which sbp_read_device_info reads as 0. */
  uint32_t max_tension_rate_mN_per_s;
} sbp_device_info;

typedef struct {
  uint64_t device_time_us;
  uint16_t state_counter; /* +1 each state message: a frozen counter is stale state */
  int32_t stage_position_um;
  int32_t stage_speed_um_per_s;
  int32_t tension_mN[3];
  uint8_t measured; /* SBP_MEASURED_* bits: which optional readings below hold values */
  int32_t tip_um[3];
  int32_t tip_direction_ppm[3]; /* unit vector x 10^6 */
  int32_t insertion_force_mN;   /* axial force on the stage's load cell */
  uint32_t faults;
  uint8_t enabled;
  uint16_t applied_command_sequence;
  /* How long before device_time_us the tracker acquired the tip (its frame's exposure), when measured has
   * SBP_MEASURED_TIP_AGE. Appended in stylet 0.17: a firmware of before sends the 66-byte form without it,
   * which sbp_read_state reads as 0 with that bit cleared. */
  uint32_t tip_age_us;
} sbp_state;

typedef struct {
  int32_t insertion_speed_um_per_s;
  int32_t tension_mN[3];
  uint64_t valid_until_us; /* device clock; the device stops and releases after it */
} sbp_command;

typedef struct {
  uint16_t acked_sequence;
  uint8_t acked_type;
  uint8_t result;
} sbp_ack;

typedef struct {
  uint64_t sender_time_us;
} sbp_heartbeat;

void sbp_make_hello(sbp_frame* frame, uint16_t sequence, const sbp_hello* message);
int sbp_read_hello(const sbp_frame* frame, sbp_hello* message);
void sbp_make_device_info(sbp_frame* frame, uint16_t sequence, const sbp_device_info* message);
int sbp_read_device_info(const sbp_frame* frame, sbp_device_info* message);
void sbp_make_state(sbp_frame* frame, uint16_t sequence, const sbp_state* message);
int sbp_read_state(const sbp_frame* frame, sbp_state* message);
void sbp_make_command(sbp_frame* frame, uint16_t sequence, const sbp_command* message);
int sbp_read_command(const sbp_frame* frame, sbp_command* message);
void sbp_make_ack(sbp_frame* frame, uint16_t sequence, const sbp_ack* message);
int sbp_read_ack(const sbp_frame* frame, sbp_ack* message);
void sbp_make_heartbeat(sbp_frame* frame, uint16_t sequence, const sbp_heartbeat* message);
int sbp_read_heartbeat(const sbp_frame* frame, sbp_heartbeat* message);
/* ENABLE, DISABLE, ESTOP, REARM: no payload. */
void sbp_make_empty(sbp_frame* frame, uint8_t type, uint16_t sequence);

/* Writes "watchdog, motor stall" for the set fault bits ("none" for 0, "unknown 0x..." for others) as a
 * NUL-terminated string, cut to capacity; returns the length it needed. */
size_t sbp_describe_faults(uint32_t faults, char* out, size_t capacity);

/* 1 for the types above, 0 for any other (a frame of an unknown type is ignored, not an error). */
int sbp_known_type(uint8_t type);

#ifdef __cplusplus
}
#endif

#endif
