// Deliberately broken controller plugins for the loader and safety tests; STYLET_TEST_VARIANT picks the
// fault.

#include <cmath>

#include "plugins/stylet_plugin_api.h"

namespace {

int g_instance = 0;

void* create(const char* config_text, char* error, size_t capacity) {
  if (config_text != nullptr && config_text[0] == 'x' && error && capacity > 8) {
    const char reason[] = "config starts with x";
    for (size_t i = 0; i < sizeof(reason); ++i) error[i] = reason[i];
    return nullptr;
  }
  return &g_instance;
}
void destroy(void*) {}
uint32_t previewLength(const void*) { return 1; }
stylet_status reset(void*) { return STYLET_OK; }
stylet_status update(void*, const stylet_measurement*, const double*, uint32_t, stylet_command* command,
                     stylet_controller_report* report) {
  *report = stylet_controller_report{};
  *command = stylet_command{};
  command->insertion_speed_mm_per_s = 10.0;
  command->tendon_tension_N[0] = 20.0;  // above every tension limit: the host must clamp it
#if STYLET_TEST_VARIANT == 4
  static int calls = 0;
  if (++calls > 3) command->bend_rate_rad_per_s[0] = std::nan("");
#endif
  return STYLET_OK;
}
const char* statusName(uint32_t) { return "test"; }
const char* lastError(const void*) { return ""; }

stylet_controller_api makeApi() {
  stylet_controller_api api{STYLET_PLUGIN_ABI_VERSION,
                            sizeof(stylet_controller_api),
                            "test",
                            "test plugin",
                            &create,
                            &destroy,
                            &previewLength,
                            &reset,
                            &update,
                            &statusName,
                            &lastError};
#if STYLET_TEST_VARIANT == 2
  api.abi_version = 99;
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
