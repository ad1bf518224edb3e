/* The stylet plugin ABI, version 4: controller plugins and driver (plant) plugins behind plain C structs.
 *
 * Compatibility policy (what a plugin built against another 4.x header can rely on):
 *  1. Every API table starts with `uint32_t abi_version; uint32_t struct_size;`, in every version, forever.
 *     STYLET_PLUGIN_ABI_VERSION is the major version: the host loads only plugins of its own major version.
 * It changes only when a member changes type, meaning or position; version 3 and older are refused.
 *  2. Within a major version structs only grow: new members are appended at the end, never inserted.
 *  3. API tables: the host refuses a table whose struct_size is below STYLET_*_API_MIN_SIZE (the members
 * every 4.x plugin has), ignores members beyond its own sizeof, and treats members beyond the plugin's
 *     struct_size as absent (NULL: not supported). Functions marked optional may also be NULL.
 *  4. Data exchanged per call (measurement, command, report, timing, shape, config) starts with
 *     `uint32_t struct_size`, set by whoever allocates it to the sizeof of its own header's version. The
 * other side reads and writes only members lying wholly within struct_size (STYLET_HAS_MEMBER) and treats the
 *     others as absent. The host zero-fills what it allocates.
 *  5. Every array of structs the ABI passes carries its stride, and is read with it, only the members within
 *     it: key tables (config_key_size), configuration values (stylet_config.value_size, since 4.2; a 4.0 or
 *     4.1 host leaves it absent: the stride is then sizeof(stylet_config_value) of 4.0), shape bodies
 *     (body_size). Arrays of plain numbers (points, tensions, twists) have a stated width instead.
 *  6. No C++ exception crosses these functions: every entry returns a status or NULL with a reason. Strings a
 *     plugin returns stay valid until the next call on the same instance (static ones for the library's
 * life).
 *
 *  7. STYLET_PLUGIN_API_VERSION_MINOR counts what 4.x added: a minor version only appends members (rule 2)
 *     and optional functions, each marked "added in 4.N" where it is declared. A plugin built against any
 *     4.x header loads in every 4.x host; each side finds what the other lacks by struct_size. 4.1: the
 *     driver's device_limits. 4.2: stylet_config.value_size. 4.3: the driver's applied_inputs. 4.4: the
 *     controller's set_limits and command_sent; stylet_device_limits.max_tension_rate_N_per_s. 4.5: the
 *     controller's set_obstacles (organs at risk). 4.6: stylet_measurement.tip_age_s (a tracker's latency).
 *
 * Units: mm, s, rad, N. Time in measurements and commands is the driver's (device) clock.
 */
#ifndef STYLET_PLUGIN_API_H
#define STYLET_PLUGIN_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define STYLET_PLUGIN_ABI_VERSION 4u
#define STYLET_PLUGIN_API_VERSION_MINOR 6u
#define STYLET_EXPORT __attribute__((visibility("default")))

/* True when the struct at ptr (with its struct_size) holds `member` of `type` whole. */
#define STYLET_HAS_MEMBER(ptr, type, member) \
  (offsetof(type, member) + sizeof(((type*)0)->member) <= (size_t)((ptr)->struct_size))

typedef enum stylet_status {
  STYLET_OK = 0,
  STYLET_INVALID_CONFIG = 1, /* create() or configure() rejected the configuration */
  STYLET_INVALID_INPUT = 2,  /* a non-finite, out-of-range or expired argument */
  STYLET_SOLVER_FAILURE = 3, /* the controller found no usable command */
  STYLET_DEVICE_FAILURE = 4, /* the plant or hardware failed; a driver is then in STYLET_DRIVER_FAULT */
  STYLET_INTERNAL_ERROR = 5,
  STYLET_INVALID_STATE = 6,    /* the call is not allowed in the driver's lifecycle state */
  STYLET_BUFFER_TOO_SMALL = 7, /* the required counts were written; call again with larger buffers */
  STYLET_NOT_SUPPORTED = 8
} stylet_status;

/* ---- Configuration: plugins declare their keys; the host validates and passes them resolved. ---- */

typedef enum stylet_key_type {
  STYLET_KEY_NUMBER = 1,            /* finite real (or +-inf with STYLET_KEY_ALLOW_INFINITY) */
  STYLET_KEY_INTEGER = 2,           /* whole number within [minimum, maximum], |value| < 2^53 */
  STYLET_KEY_TEXT = 3,              /* a string */
  STYLET_KEY_BOOLEAN = 4,           /* true or false; passed as the number 0 or 1 */
  STYLET_KEY_CHOICE = 5,            /* one of `choices` */
  STYLET_KEY_VECTOR2 = 6,           /* two numbers */
  STYLET_KEY_VECTOR3 = 7,           /* three numbers */
  STYLET_KEY_NUMBER_OR_VECTOR3 = 8, /* one number for all three or three; always passed as three */
  STYLET_KEY_NUMBER_LIST = 9,       /* one or more numbers */
  STYLET_KEY_POINT_LIST = 10,       /* rows of row_width numbers, passed row after row */
  STYLET_KEY_FILE = 11 /* a path relative to the scenario file; passed absolute, checked to exist */
} stylet_key_type;

enum {
  STYLET_KEY_REQUIRED = 1u << 0,          /* the scenario must give it (default_yaml is ignored) */
  STYLET_KEY_MINIMUM_EXCLUSIVE = 1u << 1, /* value > minimum instead of >= */
  STYLET_KEY_MAXIMUM_EXCLUSIVE = 1u << 2, /* value < maximum instead of <= */
  STYLET_KEY_ALLOW_INFINITY = 1u << 3
};

typedef struct stylet_config_key {
  const char* path;         /* below the plugin's section, dotted: "solver.max_iterations" */
  uint32_t type;            /* stylet_key_type */
  uint32_t flags;           /* STYLET_KEY_* bits */
  const char* unit;         /* "mm", "N/mm^2", "" for none */
  const char* default_yaml; /* YAML text of the default; NULL or "": none (the key is then optional) */
  const char* doc;          /* one line */
  double minimum, maximum;  /* for numbers, integers and every entry of a list; -inf / +inf for none */
  const char* choices;      /* STYLET_KEY_CHOICE: "a|b|c" */
  uint32_t row_width;       /* STYLET_KEY_POINT_LIST: numbers per row */
  uint32_t reserved;
} stylet_config_key;

typedef struct stylet_config_value {
  const char* path;      /* as declared */
  uint32_t type;         /* as declared */
  uint32_t count;        /* entries in numbers */
  const double* numbers; /* numbers, integers, booleans and lists; NULL for text */
  const char* text;      /* text, choice and file; NULL otherwise */
} stylet_config_value;

/* What create() receives: every declared key that has a value (given or default), validated. */
typedef struct stylet_config {
  uint32_t struct_size;
  uint32_t value_count;
  const stylet_config_value* values;
  const char* yaml;     /* the same resolved section as YAML text */
  double loop_period_s; /* the host calls update() (controllers) or advance() (drivers) this often */
  /* Added in 4.2: sizeof(stylet_config_value) of the host's header, the stride of values (rule 5). */
  uint32_t value_size;
  uint32_t reserved;
} stylet_config;

/* ---- Data exchanged every control period ---- */

enum {
  STYLET_MEASURED_TIP_POSITION = 1u << 0,
  STYLET_MEASURED_TIP_DIRECTION = 1u << 1,
  STYLET_MEASURED_STAGE_POSITION = 1u << 2,
  STYLET_MEASURED_TENDON_TENSIONS = 1u << 3,
  STYLET_MEASURED_INSERTION_FORCE = 1u << 4,
  STYLET_MEASURED_HOST_TIME = 1u << 5,
  STYLET_MEASURED_TIP_AGE = 1u << 6 /* added in 4.6 */
};

typedef struct stylet_measurement {
  uint32_t struct_size;
  uint32_t valid_fields; /* STYLET_MEASURED_* bits; fields without their bit are unspecified */
  double time_s;         /* the device's (or simulator's) clock when the values were acquired */
  double host_time_s;    /* the host's monotonic clock when they were received (STYLET_MEASURED_HOST_TIME) */
  double tip_position_mm[3];
  double tip_direction[3];  /* unit vector */
  double stage_position_mm; /* insertion stage travel along z */
  double tendon_tension_N[3];
  double insertion_force_N;          /* axial force the stage pushes the stylet with */
  uint64_t sequence;                 /* counts measurements from 1; repeats mean stale data */
  uint64_t applied_command_sequence; /* the last command the device applied; 0 for none */
  /* Added in 4.6 (STYLET_MEASURED_TIP_AGE): how long before time_s the tip position and direction were
   * acquired, e.g. a tracker's latency plus its frame's age. Without the bit: acquired at time_s. */
  double tip_age_s;
} stylet_measurement;

/* A command carries both representations; a plant uses the one its configuration names. */
typedef struct stylet_command {
  uint32_t struct_size;
  uint32_t reserved;
  uint64_t sequence;    /* strictly increasing from 1; a driver refuses a repeated or older one */
  double valid_until_s; /* device clock; a driver refuses a command past it and must not hold it longer */
  double insertion_speed_mm_per_s; /* u_s */
  double bend_rate_rad_per_s[2];   /* u_x, u_y (virtual inputs) */
  double tendon_tension_N[3];      /* physical inputs */
} stylet_command;

/* ---- Controller plugins ---- */

enum {
  STYLET_REPORT_TENSIONS_UNREACHABLE = 1u << 0, /* the virtual input needs more than the tendons can give */
  STYLET_REPORT_TENSION_SATURATED = 1u << 1,
  STYLET_REPORT_SOLVER_FAILED = 1u << 2 /* no converged solution: the command is the best point found */
};

typedef struct stylet_controller_report {
  uint32_t struct_size;
  uint32_t solver_status; /* plugin-specific code, named by status_name */
  uint32_t iterations;    /* objective evaluations */
  uint32_t flags;         /* STYLET_REPORT_* bits */
  double cost;
  double planned_tip_position_mm[3]; /* end of the plan, for display; NaN if unknown */
} stylet_controller_report;

typedef struct stylet_controller_timing {
  uint32_t struct_size;
  uint32_t preview_length;  /* reference points update() reads: t_k, t_k + step, ..., >= 1 */
  double prediction_step_s; /* the step the controller plans with (> 0); the preview is sampled at it */
} stylet_controller_timing;

/* What the host enforces on every command it sends, the tighter of its safety limits and the device's own,
 * for a controller to plan within (added in 4.4). */
typedef struct stylet_actuation_limits {
  uint32_t struct_size;
  uint32_t reserved;
  double max_tension_N;
  double max_tension_rate_N_per_s; /* change from one command to the next, per second; +inf: none */
  double min_insertion_speed_mm_per_s;
  double max_insertion_speed_mm_per_s;
} stylet_actuation_limits;

/* An organ at risk as a controller sees it (added in 4.5): the host evaluates its distance, so a controller
 * needs no geometry library. In the plant's frame. */
typedef struct stylet_obstacle {
  const char* name;
  /* The distance the needle's centerline keeps from the organ's surface: its margin plus the needle's
   * radius [mm]. */
  double required_clearance_mm;
  /* Signed distance [mm] of point_mm from the surface (negative inside) and its gradient (a unit vector).
   * Returns STYLET_OK or STYLET_INVALID_INPUT (non-finite point). Allocates nothing; safe to call from the
   * thread that calls update(). */
  stylet_status (*signed_distance)(const void* context, const double point_mm[3], double* distance_mm,
                                   double gradient[3]);
  const void* context;
} stylet_obstacle;

typedef struct stylet_obstacles {
  uint32_t struct_size;
  uint32_t obstacle_size; /* sizeof(stylet_obstacle) of the host's header: the stride (rule 5) */
  uint32_t count;
  uint32_t reserved;
  const stylet_obstacle* obstacles; /* valid, with their contexts, until destroy() */
} stylet_obstacles;

typedef struct stylet_controller_api {
  uint32_t abi_version; /* STYLET_PLUGIN_ABI_VERSION */
  uint32_t struct_size; /* sizeof(stylet_controller_api) */
  const char* name;
  const char* description;
  const char* version; /* the plugin's own version */
  const stylet_config_key* config_keys;
  uint32_t config_key_count;
  uint32_t config_key_size; /* sizeof(stylet_config_key): the table's stride */
  /* Returns NULL and writes a one-line reason into error on rejection. */
  void* (*create)(const stylet_config* config, char* error, size_t error_capacity);
  void (*destroy)(void* instance);
  stylet_status (*timing)(const void* instance, stylet_controller_timing* timing);
  stylet_status (*reset)(void* instance);
  /* reference_preview_mm: preview_count points (3 doubles each) prediction_step_s apart. Allocates nothing.
   */
  stylet_status (*update)(void* instance, const stylet_measurement* measurement,
                          const double* reference_preview_mm, uint32_t preview_count, stylet_command* command,
                          stylet_controller_report* report);
  const char* (*status_name)(uint32_t solver_status);
  const char* (*last_error)(const void* instance);
  /* Optional (added in 4.4): the limits the host enforces, once the plant has started (so the device's own
   * are in) and before reset(). */
  stylet_status (*set_limits)(void* instance, const stylet_actuation_limits* limits);
  /* Optional (added in 4.4): the command the host sent after update(): clamped to its limits, or the
   * previous one held when update() was late. The reference a controller's rate bound starts from. */
  stylet_status (*command_sent)(void* instance, const stylet_command* command);
  /* Optional (added in 4.5): the organs at risk of the run, after set_limits and before reset(), for a
   * controller that keeps its distance. STYLET_NOT_SUPPORTED (with last_error saying why) when it does not
   * keep them; the host then says so and its own guard alone stops a run before a margin. */
  stylet_status (*set_obstacles)(void* instance, const stylet_obstacles* obstacles);
} stylet_controller_api;

#define STYLET_CONTROLLER_API_MIN_SIZE \
  (offsetof(stylet_controller_api, last_error) + sizeof(((stylet_controller_api*)0)->last_error))

/* ---- Driver plugins ---- */

/* Lifecycle (as ros2_control's hardware components):
 *   create -> UNCONFIGURED -configure-> INACTIVE -activate-> ACTIVE -deactivate-> INACTIVE -cleanup->
 * UNCONFIGURED Commands and advance() are accepted only when ACTIVE. A failure puts the driver in FAULT with
 * a reason (last_error); clear_fault() leaves FAULT for INACTIVE and is called only when a person asks.
 * release() is allowed in every state and always tries to reach the safe state (tensions released, stage
 * stopped). */
typedef enum stylet_driver_state {
  STYLET_DRIVER_UNCONFIGURED = 0,
  STYLET_DRIVER_INACTIVE = 1,
  STYLET_DRIVER_ACTIVE = 2,
  STYLET_DRIVER_FAULT = 3
} stylet_driver_state;

enum {
  STYLET_DRIVER_SIMULATED = 1u << 0,   /* a simulator: runs as fast as the host calls it */
  STYLET_DRIVER_HARDWARE = 1u << 1,    /* moves a real device */
  STYLET_DRIVER_CAN_RESET = 1u << 2,   /* reset() returns it to its initial state by itself (simulators) */
  STYLET_DRIVER_NEEDS_HOMING = 1u << 3 /* a person must home it; the host never does */
};

/* What a configured plant does with a command besides the insertion speed (it always applies u_s). */
enum {
  STYLET_APPLIES_VIRTUAL_INPUTS = 1u << 0, /* the bending rates u_x, u_y */
  STYLET_APPLIES_TENSIONS = 1u << 1        /* the tendon tensions */
};

typedef enum stylet_body_kind { STYLET_BODY_LINK = 0, STYLET_BODY_DISK = 1 } stylet_body_kind;

typedef struct stylet_shape_body {
  double position_mm[3]; /* the body frame's origin (a link's proximal joint, a disk's centre) */
  double
      orientation[4]; /* unit quaternion w, x, y, z from the body frame to the world; the body's axis is z */
  double length_mm;   /* along the body's z from its origin */
  double radius_mm;
  uint32_t kind; /* stylet_body_kind */
  uint32_t reserved;
} stylet_shape_body;

/* The plant's shape now. The caller sets the capacities and buffers; the driver sets every count. When a
 * count exceeds its capacity the driver returns STYLET_BUFFER_TOO_SMALL (counts set, buffers unspecified). */
typedef struct stylet_shape {
  uint32_t struct_size;
  uint32_t body_size;    /* sizeof(stylet_shape_body) of the caller's array: its stride */
  double* centerline_mm; /* 3 doubles per point, base first, tip last */
  uint32_t centerline_capacity, centerline_count;
  double centerline_radius_mm; /* the tube drawn along the centerline */
  stylet_shape_body* bodies;
  uint32_t body_capacity, body_count;
  uint32_t* tendon_point_counts; /* points of each tendon's route, tendon 1 first */
  uint32_t tendon_capacity, tendon_count;
  double* tendon_points_mm; /* every tendon's route points, 3 doubles each, one tendon after the other */
  uint32_t tendon_point_capacity, tendon_point_total;
} stylet_shape;

/* The limits a device reports of itself (its firmware's), for the host to enforce as well as its own. */
typedef struct stylet_device_limits {
  uint32_t struct_size;
  uint32_t reserved;
  double max_tension_N;
  double max_insertion_speed_mm_per_s;
  double min_insertion_speed_mm_per_s;
  double max_depth_mm; /* stage travel */
  /* Added in 4.4: the fastest change of a commanded tension the device accepts or follows; 0: none said. */
  double max_tension_rate_N_per_s;
} stylet_device_limits;

typedef struct stylet_driver_api {
  uint32_t abi_version; /* STYLET_PLUGIN_ABI_VERSION */
  uint32_t struct_size; /* sizeof(stylet_driver_api) */
  const char* name;
  const char* description;
  const char* version;
  uint32_t capabilities; /* STYLET_DRIVER_* bits */
  uint32_t reserved;
  const stylet_config_key* config_keys;
  uint32_t config_key_count;
  uint32_t config_key_size;
  void* (*create)(const stylet_config* config, char* error, size_t error_capacity); /* -> UNCONFIGURED */
  void (*destroy)(void* instance);
  stylet_status (*configure)(void* instance);  /* open the device, handshake, check it */
  stylet_status (*activate)(void* instance);   /* start accepting commands */
  stylet_status (*deactivate)(void* instance); /* stop accepting commands; leaves the safe state */
  stylet_status (*cleanup)(void* instance);    /* close the device */
  uint32_t (*state)(const void* instance);     /* stylet_driver_state */
  stylet_status (*clear_fault)(void* instance);
  /* Only with STYLET_DRIVER_CAN_RESET (NULL otherwise): back to the initial state, the clock at 0 s. */
  stylet_status (*reset)(void* instance);
  stylet_status (*read_measurement)(void* instance, stylet_measurement* measurement);
  stylet_status (*write_command)(void* instance, const stylet_command* command);
  /* Simulators integrate duration_s; hardware waits until its clock has advanced by duration_s. */
  stylet_status (*advance)(void* instance, double duration_s);
  /* Safe stop: tensions released, insertion stopped. A failure here is reported to the user. */
  stylet_status (*release)(void* instance);
  const char* (*last_error)(const void* instance);
  /* Optional: the plant's shape (stylet_shape). */
  stylet_status (*shape)(void* instance, stylet_shape* shape);
  /* Optional: twist [rad] of each articulated link about its axis relative to the shaft, proximal first;
   * *count is set to how many there are, STYLET_BUFFER_TOO_SMALL when above capacity. */
  stylet_status (*articulated_twist)(void* instance, double* twist_rad, uint32_t capacity, uint32_t* count);
  /* Optional (added in 4.1): the device's own limits, known after configure(); STYLET_NOT_SUPPORTED when it
   * reports none. The host enforces the lower of these and its own. */
  stylet_status (*device_limits)(void* instance, stylet_device_limits* limits);
  /* Optional (added in 4.3): STYLET_APPLIES_* bits of what the plant, as configured, applies of a command;
   * 0 when it does not say. A host refuses a plant that would ignore what it is going to be sent (a plant
   * that applies no tensions behind a tension device). */
  uint32_t (*applied_inputs)(const void* instance);
} stylet_driver_api;

#define STYLET_DRIVER_API_MIN_SIZE \
  (offsetof(stylet_driver_api, last_error) + sizeof(((stylet_driver_api*)0)->last_error))

typedef const stylet_controller_api* (*stylet_controller_entry_fn)(void);
typedef const stylet_driver_api* (*stylet_driver_entry_fn)(void);

#define STYLET_CONTROLLER_ENTRY "stylet_controller_entry"
#define STYLET_DRIVER_ENTRY "stylet_driver_entry"

#ifdef __cplusplus
}
#endif

#endif /* STYLET_PLUGIN_API_H */
