/* The stylet plugin ABI: a controller plugin and driver (plant) plugins behind plain C structs.
 *
 * Stability policy: STYLET_PLUGIN_ABI_VERSION changes whenever a struct below changes layout or meaning.
 * New function pointers are only ever appended; the host checks abi_version and struct_size and refuses a
 * plugin that does not match. No C++ exception may cross these functions: every entry returns a status.
 *
 * Units: mm, s, rad, N. Time is owned by the driver: measurements carry the driver's clock.
 */
#ifndef STYLET_PLUGIN_API_H
#define STYLET_PLUGIN_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define STYLET_PLUGIN_ABI_VERSION 3u /* 2: stylet_driver_api.articulated_twist; 3: insertion_force_N */
#define STYLET_EXPORT __attribute__((visibility("default")))

typedef enum stylet_status {
  STYLET_OK = 0,
  STYLET_INVALID_CONFIG = 1, /* create() rejected its configuration */
  STYLET_INVALID_INPUT = 2,  /* a non-finite or out-of-range argument */
  STYLET_SOLVER_FAILURE = 3, /* the controller found no usable command */
  STYLET_DEVICE_FAILURE = 4, /* the driver's plant or hardware failed */
  STYLET_INTERNAL_ERROR = 5
} stylet_status;

/* What a driver measures. Fields whose flag is not set in valid_fields are unspecified. */
enum {
  STYLET_MEASURED_TIP_POSITION = 1u << 0,
  STYLET_MEASURED_TIP_DIRECTION = 1u << 1,
  STYLET_MEASURED_STAGE_POSITION = 1u << 2,
  STYLET_MEASURED_TENDON_TENSIONS = 1u << 3,
  STYLET_MEASURED_INSERTION_FORCE = 1u << 4
};

typedef struct stylet_measurement {
  double time_s; /* the driver's clock */
  double tip_position_mm[3];
  double tip_direction[3];  /* unit vector */
  double stage_position_mm; /* insertion stage travel along z */
  double tendon_tension_N[3];
  double insertion_force_N; /* axial force the stage pushes the stylet with (tissue friction + cutting) */
  uint32_t valid_fields;    /* STYLET_MEASURED_* bits */
  uint32_t reserved;
} stylet_measurement;

/* A command carries both representations; a plant uses the one its configuration names. */
typedef struct stylet_command {
  double insertion_speed_mm_per_s; /* u_s */
  double bend_rate_rad_per_s[2];   /* u_x, u_y (virtual inputs) */
  double tendon_tension_N[3];      /* physical inputs */
} stylet_command;

enum {
  STYLET_REPORT_TENSIONS_UNREACHABLE = 1u << 0, /* the virtual input needs more than the tendons can give */
  STYLET_REPORT_TENSION_SATURATED = 1u << 1
};

typedef struct stylet_controller_report {
  uint32_t solver_status; /* plugin-specific code, named by status_name */
  uint32_t iterations;    /* objective evaluations */
  uint32_t flags;         /* STYLET_REPORT_* bits */
  uint32_t reserved;
  double cost;
  double planned_tip_position_mm[3]; /* end of the plan, for display; NaN if unknown */
} stylet_controller_report;

typedef struct stylet_controller_api {
  uint32_t abi_version; /* STYLET_PLUGIN_ABI_VERSION */
  uint32_t struct_size; /* sizeof(stylet_controller_api) */
  const char* name;
  const char* description;
  /* config_text: YAML. Returns NULL and writes a one-line reason into error on rejection. */
  void* (*create)(const char* config_text, char* error, size_t error_capacity);
  void (*destroy)(void* instance);
  /* How many reference points update() reads: t_k, t_k + Ts, ... */
  uint32_t (*preview_length)(const void* instance);
  stylet_status (*reset)(void* instance);
  /* reference_preview_mm: preview_count points, 3 doubles each. Allocates nothing. */
  stylet_status (*update)(void* instance, const stylet_measurement* measurement,
                          const double* reference_preview_mm, uint32_t preview_count, stylet_command* command,
                          stylet_controller_report* report);
  const char* (*status_name)(uint32_t solver_status);
  const char* (*last_error)(const void* instance);
} stylet_controller_api;

typedef struct stylet_driver_api {
  uint32_t abi_version; /* STYLET_PLUGIN_ABI_VERSION */
  uint32_t struct_size; /* sizeof(stylet_driver_api) */
  const char* name;
  const char* description;
  void* (*create)(const char* config_text, char* error, size_t error_capacity);
  void (*destroy)(void* instance);
  /* Back to the configured initial state; the clock restarts at 0 s. */
  stylet_status (*reset)(void* instance);
  stylet_status (*read_measurement)(void* instance, stylet_measurement* measurement);
  stylet_status (*write_command)(void* instance, const stylet_command* command);
  /* Simulators integrate duration_s; hardware waits until its clock has advanced by duration_s. */
  stylet_status (*advance)(void* instance, double duration_s);
  /* Safe stop: tensions released, insertion stopped. Must succeed whenever possible. */
  stylet_status (*release)(void* instance);
  /* Optional (may be NULL): writes up to capacity centerline points (3 doubles each), returns the count. */
  uint32_t (*centerline)(void* instance, double* points_mm, uint32_t capacity);
  const char* (*last_error)(const void* instance);
  /* Optional (may be NULL): twist of each articulated link about its axis relative to the shaft [rad],
   * proximal first; writes up to capacity values, returns the count. */
  uint32_t (*articulated_twist)(void* instance, double* twist_rad, uint32_t capacity);
} stylet_driver_api;

typedef const stylet_controller_api* (*stylet_controller_entry_fn)(void);
typedef const stylet_driver_api* (*stylet_driver_entry_fn)(void);

#define STYLET_CONTROLLER_ENTRY "stylet_controller_entry"
#define STYLET_DRIVER_ENTRY "stylet_driver_entry"

#ifdef __cplusplus
}
#endif

#endif /* STYLET_PLUGIN_API_H */
