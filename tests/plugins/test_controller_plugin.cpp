// Deliberately broken controller plugins for the loader and safety tests, written against the raw C ABI;
// STYLET_TEST_VARIANT picks the fault.

#include <stylet/plugin_api.h>

#include <cmath>
#include <cstdlib>

namespace {

int g_instance = 0;

void* create(const stylet_config* config, char* error, size_t capacity) {
  if (config != nullptr && config->yaml != nullptr && config->yaml[0] == 'x' && error && capacity > 24) {
    const char reason[] = "config starts with x";
    for (size_t i = 0; i < sizeof(reason); ++i) error[i] = reason[i];
    return nullptr;
  }
  return &g_instance;
}
void destroy(void*) {}
stylet_status timing(const void*, stylet_controller_timing* t) {
  t->preview_length = 1;
  t->prediction_step_s = 0.0;
  return STYLET_OK;
}
stylet_status reset(void*) { return STYLET_OK; }
stylet_status update(void*, const stylet_measurement*, const double*, uint32_t, stylet_command* command,
                     [[maybe_unused]] stylet_controller_report* report) {
  command->insertion_speed_mm_per_s = 10.0;
  command->tendon_tension_N[0] = 20.0;  // above every tension limit: the host must clamp it
#if STYLET_TEST_VARIANT == 5
  if (report != nullptr) report->flags |= STYLET_REPORT_SOLVER_FAILED;  // a usable but unconverged command
#endif
#if STYLET_TEST_VARIANT == 4
  static int calls = 0;
  if (++calls > 3) command->bend_rate_rad_per_s[0] = std::nan("");
#endif
#if STYLET_TEST_VARIANT == 6
  static int solves = 0;
  if (++solves > 3) std::abort();  // a plugin that brings its host process down
#endif
  return STYLET_OK;
}
const char* statusName(uint32_t) { return "test"; }
const char* lastError(const void*) { return ""; }

stylet_controller_api makeApi() {
  stylet_controller_api api{};
  api.abi_version = STYLET_PLUGIN_ABI_VERSION;
  api.struct_size = sizeof(stylet_controller_api);
  api.name = "test";
  api.description = "test plugin";
  api.version = "0";
  api.create = &create;
  api.destroy = &destroy;
  api.timing = &timing;
  api.reset = &reset;
  api.update = &update;
  api.status_name = &statusName;
  api.last_error = &lastError;
#if STYLET_TEST_VARIANT == 2
  api.abi_version = 3;  // a plugin of the previous major version
#elif STYLET_TEST_VARIANT == 3
  api.struct_size = 8;
#endif
  return api;
}
const stylet_controller_api kApi = makeApi();

}  // namespace

#if STYLET_TEST_VARIANT != 1
extern "C" STYLET_EXPORT const stylet_controller_api* stylet_controller_entry(void) { return &kApi; }
#endif
