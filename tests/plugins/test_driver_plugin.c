/* A driver plugin in plain C99 against the raw ABI header, built twice by the tests: against a header older
 * than the host's (the 4.0 minimum: no shape or twist functions) and against a newer one (members appended to
 * the API table, the measurement and the command). The plant: the tip moves along z at the commanded speed.
 */

#include <math.h>
#include <stddef.h>
#include <stylet/plugin_api.h>

typedef struct test_plant {
  uint32_t state;
  double time_s, depth_mm, speed_mm_per_s;
  uint64_t last_command;
  const char* error;
} test_plant;

static test_plant g_plant;

static void* create(const stylet_config* config, char* error, size_t capacity) {
  (void)config, (void)error, (void)capacity;
  g_plant = (test_plant){STYLET_DRIVER_UNCONFIGURED, 0.0, 0.0, 0.0, 0, ""};
  return &g_plant;
}
static void destroy(void* instance) { (void)instance; }
static stylet_status to(void* instance, uint32_t from, uint32_t next) {
  test_plant* p = (test_plant*)instance;
  if (p->state != from) {
    p->error = "not allowed in this state";
    return STYLET_INVALID_STATE;
  }
  p->state = next;
  return STYLET_OK;
}
static stylet_status configure(void* i) {
  ((test_plant*)i)->last_command = 0; /* a new session's commands count from 1 again */
  return to(i, STYLET_DRIVER_UNCONFIGURED, STYLET_DRIVER_INACTIVE);
}
static stylet_status activate(void* i) { return to(i, STYLET_DRIVER_INACTIVE, STYLET_DRIVER_ACTIVE); }
static stylet_status deactivate(void* i) {
  ((test_plant*)i)->speed_mm_per_s = 0.0;
  return to(i, STYLET_DRIVER_ACTIVE, STYLET_DRIVER_INACTIVE);
}
static stylet_status cleanup(void* i) { return to(i, STYLET_DRIVER_INACTIVE, STYLET_DRIVER_UNCONFIGURED); }
static uint32_t state(const void* i) { return ((const test_plant*)i)->state; }
static stylet_status clearFault(void* i) { return to(i, STYLET_DRIVER_FAULT, STYLET_DRIVER_INACTIVE); }
static stylet_status reset(void* i) {
  test_plant* p = (test_plant*)i;
  p->time_s = p->depth_mm = p->speed_mm_per_s = 0.0;
  return STYLET_OK;
}
static stylet_status readMeasurement(void* i, stylet_measurement* m) {
  const test_plant* p = (const test_plant*)i;
  m->valid_fields =
      STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION | STYLET_MEASURED_STAGE_POSITION;
  m->time_s = p->time_s;
  m->tip_position_mm[0] = m->tip_position_mm[1] = 0.0;
  m->tip_position_mm[2] = p->depth_mm;
  m->tip_direction[0] = m->tip_direction[1] = 0.0;
  m->tip_direction[2] = 1.0;
  m->stage_position_mm = p->depth_mm;
  m->applied_command_sequence = p->last_command;
#ifdef STYLET_TEST_NEWER_HEADER
  /* A member the host may not have: written only when the host's struct holds it (rule 4). */
  if (STYLET_HAS_MEMBER(m, stylet_measurement, future_quality)) m->future_quality = 1.0;
  m->valid_fields |= STYLET_MEASURED_TIP_AGE; /* a tracker's latency (4.6) */
  m->tip_age_s = 0.025;
#endif
  return STYLET_OK;
}
static stylet_status writeCommand(void* i, const stylet_command* c) {
  test_plant* p = (test_plant*)i;
  if (p->state != STYLET_DRIVER_ACTIVE || c->sequence <= p->last_command ||
      !isfinite(c->insertion_speed_mm_per_s)) {
    p->error = "refused command";
    return STYLET_INVALID_INPUT;
  }
  p->speed_mm_per_s = c->insertion_speed_mm_per_s;
  p->last_command = c->sequence;
  return STYLET_OK;
}
static stylet_status advance(void* i, double duration_s) {
  test_plant* p = (test_plant*)i;
  p->depth_mm += p->speed_mm_per_s * duration_s;
  p->time_s += duration_s;
#ifdef STYLET_TEST_FAULTS_PAST_5_MM
  /* A plant that stops itself: its fault latches until clear_fault. */
  if (p->depth_mm > 5.0) {
    p->state = STYLET_DRIVER_FAULT;
    p->error = "the stage stalled past 5 mm";
    return STYLET_DEVICE_FAILURE;
  }
#endif
  return STYLET_OK;
}
static stylet_status release(void* i) {
#ifdef STYLET_TEST_RELEASE_FAILS
  ((test_plant*)i)->error = "tendon motor 2 does not respond";
  return STYLET_DEVICE_FAILURE;
#else
  ((test_plant*)i)->speed_mm_per_s = 0.0;
  return STYLET_OK;
#endif
}
static const char* lastError(const void* i) { return ((const test_plant*)i)->error; }
#ifdef STYLET_TEST_NEWER_HEADER
static stylet_status futureCall(void* i) {
  (void)i;
  return STYLET_OK;
}
#endif

static stylet_driver_api g_api;

STYLET_EXPORT const stylet_driver_api* stylet_driver_entry(void) {
  g_api.abi_version = STYLET_PLUGIN_ABI_VERSION;
  g_api.struct_size = sizeof(stylet_driver_api);
  g_api.name = "test_plain_c";
  g_api.description = "straight insertion, plain C";
  g_api.version = "0";
  g_api.capabilities = STYLET_DRIVER_SIMULATED | STYLET_DRIVER_CAN_RESET;
  g_api.create = create;
  g_api.destroy = destroy;
  g_api.configure = configure;
  g_api.activate = activate;
  g_api.deactivate = deactivate;
  g_api.cleanup = cleanup;
  g_api.state = state;
  g_api.clear_fault = clearFault;
  g_api.reset = reset;
  g_api.read_measurement = readMeasurement;
  g_api.write_command = writeCommand;
  g_api.advance = advance;
  g_api.release = release;
  g_api.last_error = lastError;
#ifdef STYLET_TEST_NEWER_HEADER
  g_api.future_call = futureCall;
#endif
  return &g_api;
}
