#pragma once
/// @file
/// The entry-point boilerplate: the glue between the C ABI and a plugin's C++ class (the lifecycle, the
/// command checks, exceptions turned into statuses) and the macros STYLET_CONTROLLER_PLUGIN and
/// STYLET_DRIVER_PLUGIN that export it.

#include <stylet/plugin_api.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "stylet/sdk/config.hpp"
#include "stylet/sdk/controller.hpp"
#include "stylet/sdk/driver.hpp"
#include "stylet/sdk/error.hpp"
#include "stylet/sdk/key_table.hpp"
#include "stylet/sdk/shape_writer.hpp"
#include "stylet/sdk/sized_structs.hpp"

namespace stylet::sdk {

namespace detail {

template <typename Body>
stylet_status guarded(std::string& last_error, stylet_status failure, Body&& body) noexcept {
  try {
    return body();
  } catch (const Error& e) {
    last_error = e.what();
    return e.status();
  } catch (const std::exception& e) {
    last_error = e.what();
  } catch (...) {
    last_error = "unknown exception";
  }
  return failure;
}

template <typename Make>
void* guardedCreate(char* error, std::size_t capacity, Make&& make) noexcept {
  try {
    return static_cast<void*>(make());
  } catch (const std::exception& e) {
    copyErrorText(e.what(), error, capacity);
  } catch (...) {
    copyErrorText("unknown exception", error, capacity);
  }
  return nullptr;
}

// A controller may name its solver statuses with `static const char* statusName(uint32_t)`.
template <typename T, typename = void>
struct StatusNames {
  static const char* name(uint32_t status) { return status == 0 ? "ok" : "failed"; }
};
template <typename T>
struct StatusNames<T, std::void_t<decltype(T::statusName(0u))>> {
  static const char* name(uint32_t status) { return T::statusName(status); }
};

template <typename T>
const KeyTable& keyTable() {
  static const KeyTable table = [] {
    KeyTable keys;
    T::declareKeys(keys);
    return keys;
  }();
  return table;
}

template <typename T>
struct ControllerGlue {
  struct Instance {
    std::unique_ptr<Controller> controller;
    std::string last_error;
  };
  static Instance* self(const void* p) { return static_cast<Instance*>(const_cast<void*>(p)); }

  static void* create(const stylet_config* config, char* error, size_t capacity) {
    return guardedCreate(error, capacity, [&] {
      return new Instance{std::make_unique<T>(Config(config)), {}};
    });
  }
  static void destroy(void* p) { delete self(p); }
  static stylet_status timing(const void* p, stylet_controller_timing* out) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (out == nullptr) throw Error(STYLET_INVALID_INPUT, "timing: no output");
      const ControllerTiming t = self(p)->controller->timing();
      stylet_controller_timing value{sizeof(stylet_controller_timing), t.preview_length, t.prediction_step_s};
      writeSized(value, *out);
      return STYLET_OK;
    });
  }
  static stylet_status reset(void* p) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      self(p)->controller->reset();
      return STYLET_OK;
    });
  }
  static stylet_status setLimits(void* p, const stylet_actuation_limits* limits) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (limits == nullptr) throw Error(STYLET_INVALID_INPUT, "set_limits: null argument");
      self(p)->controller->setLimits(readSized(*limits));
      return STYLET_OK;
    });
  }
  static stylet_status setObstacles(void* p, const stylet_obstacles* given) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (given == nullptr) throw Error(STYLET_INVALID_INPUT, "set_obstacles: null argument");
      const stylet_obstacles list = readSized(*given);
      std::vector<Obstacle> obstacles;
      for (uint32_t i = 0; i < list.count; ++i) {
        // Each entry read with the host's stride, no further than this header's members (rule 5).
        stylet_obstacle entry{};
        std::memcpy(&entry,
                    reinterpret_cast<const char*>(list.obstacles) + std::size_t{i} * list.obstacle_size,
                    std::min<std::size_t>(list.obstacle_size, sizeof(entry)));
        if (entry.signed_distance == nullptr)
          throw Error(STYLET_INVALID_INPUT, "set_obstacles: an obstacle without a distance");
        obstacles.push_back({entry.name ? entry.name : "", entry.required_clearance_mm, entry.signed_distance,
                             entry.context});
      }
      self(p)->controller->setObstacles(obstacles);
      return STYLET_OK;
    });
  }
  static stylet_status commandSent(void* p, const stylet_command* command) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (command == nullptr) throw Error(STYLET_INVALID_INPUT, "command_sent: null argument");
      self(p)->controller->commandSent(readSized(*command));
      return STYLET_OK;
    });
  }
  static stylet_status update(void* p, const stylet_measurement* measurement, const double* preview,
                              uint32_t preview_count, stylet_command* command,
                              stylet_controller_report* report) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (measurement == nullptr || preview == nullptr || command == nullptr || report == nullptr)
        throw Error(STYLET_INVALID_INPUT, "update: null argument");
      stylet_command c{};
      c.struct_size = sizeof(c);
      stylet_controller_report r{};
      r.struct_size = sizeof(r);
      for (double& v : r.planned_tip_position_mm) v = std::nan("");
      self(p)->controller->update(readSized(*measurement), preview, preview_count, c, r);
      writeSized(c, *command);
      writeSized(r, *report);
      return STYLET_OK;
    });
  }
  static const char* lastError(const void* p) { return self(p)->last_error.c_str(); }
};

template <typename T>
struct DriverGlue {
  struct Instance {
    std::unique_ptr<Driver> driver;
    std::string last_error;
    stylet_driver_state state = STYLET_DRIVER_UNCONFIGURED;
    std::string fault;  // why it is in FAULT
    uint64_t measurements = 0, last_command = 0;
    double valid_until_s = std::numeric_limits<double>::infinity();
  };
  static Instance* self(const void* p) { return static_cast<Instance*>(const_cast<void*>(p)); }

  // Runs body in one of the allowed states; a failure (other than a refused call) latches FAULT.
  template <typename Body>
  static stylet_status inState(void* p, std::initializer_list<stylet_driver_state> allowed, const char* call,
                               Body&& body) {
    Instance& in = *self(p);
    bool ok = false;
    for (stylet_driver_state s : allowed) ok = ok || in.state == s;
    if (!ok) {
      static const char* names[] = {"unconfigured", "inactive", "active", "fault"};
      in.last_error = std::string(call) + ": not allowed while " + names[in.state] +
                      (in.state == STYLET_DRIVER_FAULT ? " (" + in.fault + ")" : "");
      return STYLET_INVALID_STATE;
    }
    const stylet_status status = guarded(in.last_error, STYLET_DEVICE_FAILURE, [&] {
      body(in);
      return STYLET_OK;
    });
    if (status == STYLET_DEVICE_FAILURE || status == STYLET_INTERNAL_ERROR) {
      in.state = STYLET_DRIVER_FAULT;
      in.fault = in.last_error;
    }
    return status;
  }

  static void* create(const stylet_config* config, char* error, size_t capacity) {
    return guardedCreate(error, capacity, [&] {
      auto* in = new Instance;
      try {
        in->driver = std::make_unique<T>(Config(config));
      } catch (...) {
        delete in;
        throw;
      }
      return in;
    });
  }
  static void destroy(void* p) { delete self(p); }
  static stylet_status configure(void* p) {
    return inState(p, {STYLET_DRIVER_UNCONFIGURED}, "configure", [](Instance& in) {
      in.driver->configure();
      in.state = STYLET_DRIVER_INACTIVE;
    });
  }
  static stylet_status activate(void* p) {
    return inState(p, {STYLET_DRIVER_INACTIVE}, "activate", [](Instance& in) {
      in.driver->activate();
      in.state = STYLET_DRIVER_ACTIVE;
    });
  }
  static stylet_status deactivate(void* p) {
    return inState(p, {STYLET_DRIVER_ACTIVE}, "deactivate", [](Instance& in) {
      in.driver->deactivate();
      in.state = STYLET_DRIVER_INACTIVE;
      in.valid_until_s = std::numeric_limits<double>::infinity();  // the safe state may be held
    });
  }
  static stylet_status cleanup(void* p) {
    return inState(p, {STYLET_DRIVER_INACTIVE}, "cleanup", [](Instance& in) {
      in.driver->cleanup();
      in.state = STYLET_DRIVER_UNCONFIGURED;
    });
  }
  static uint32_t state(const void* p) { return self(p)->state; }
  static stylet_status clearFault(void* p) {
    return inState(p, {STYLET_DRIVER_FAULT}, "clear_fault", [](Instance& in) {
      in.driver->clearFault();
      in.state = STYLET_DRIVER_INACTIVE;
      in.fault.clear();
    });
  }
  static stylet_status reset(void* p) {
    return inState(p, {STYLET_DRIVER_INACTIVE, STYLET_DRIVER_ACTIVE}, "reset", [](Instance& in) {
      in.driver->reset();
      in.last_command = 0;
      in.valid_until_s = std::numeric_limits<double>::infinity();
    });
  }
  static stylet_status readMeasurement(void* p, stylet_measurement* out) {
    return inState(p, {STYLET_DRIVER_INACTIVE, STYLET_DRIVER_ACTIVE}, "read_measurement", [&](Instance& in) {
      if (out == nullptr) throw Error(STYLET_INVALID_INPUT, "read_measurement: no output");
      stylet_measurement m{};
      m.struct_size = sizeof(m);
      in.driver->read(m);
      m.sequence = ++in.measurements;
      m.applied_command_sequence = in.last_command;
      writeSized(m, *out);
    });
  }
  static stylet_status writeCommand(void* p, const stylet_command* given) {
    return inState(p, {STYLET_DRIVER_ACTIVE}, "write_command", [&](Instance& in) {
      if (given == nullptr) throw Error(STYLET_INVALID_INPUT, "write_command: no command");
      const stylet_command c = readSized(*given);
      if (c.sequence <= in.last_command)
        throw Error(STYLET_INVALID_INPUT, "write_command: sequence " + std::to_string(c.sequence) +
                                              " is not after " + std::to_string(in.last_command));
      const double now = in.driver->clockS();
      if (!(c.valid_until_s >= now))
        throw Error(STYLET_INVALID_INPUT, "write_command: command " + std::to_string(c.sequence) +
                                              " expired (valid until " + std::to_string(c.valid_until_s) +
                                              " s, clock " + std::to_string(now) + " s)");
      in.driver->write(c);
      in.last_command = c.sequence;
      in.valid_until_s = c.valid_until_s;
    });
  }
  static stylet_status advance(void* p, double duration_s) {
    return inState(p, {STYLET_DRIVER_ACTIVE}, "advance", [&](Instance& in) {
      if (!(duration_s >= 0.0) || !std::isfinite(duration_s))
        throw Error(STYLET_INVALID_INPUT, "advance: duration must be finite and >= 0");
      // A command is never held past its expiry: the plant would run on a stale command.
      const double end = in.driver->clockS() + duration_s;
      if (end > in.valid_until_s + 1e-9) {
        in.driver->release();
        throw Error(STYLET_INVALID_INPUT, "advance: to " + std::to_string(end) + " s would hold command " +
                                              std::to_string(in.last_command) + " past its expiry at " +
                                              std::to_string(in.valid_until_s) + " s (released)");
      }
      in.driver->advance(duration_s);
    });
  }
  static stylet_status release(void* p) {
    Instance& in = *self(p);
    const stylet_status status = guarded(in.last_error, STYLET_DEVICE_FAILURE, [&] {
      in.driver->release();
      in.valid_until_s = std::numeric_limits<double>::infinity();  // the safe state may be held
      return STYLET_OK;
    });
    if (status != STYLET_OK) {
      in.state = STYLET_DRIVER_FAULT;
      in.fault = in.last_error;
    }
    return status;
  }
  static const char* lastError(const void* p) { return self(p)->last_error.c_str(); }
  static stylet_status shape(void* p, stylet_shape* out) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (out == nullptr) throw Error(STYLET_INVALID_INPUT, "shape: no output");
      return self(p)->driver->shape(*out);
    });
  }
  static stylet_status articulatedTwist(void* p, double* twist, uint32_t capacity, uint32_t* count) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (count == nullptr) throw Error(STYLET_INVALID_INPUT, "articulated_twist: no count");
      return self(p)->driver->articulatedTwist(twist, capacity, count);
    });
  }
  static uint32_t appliedInputs(const void* p) {
    try {
      return self(p)->driver->appliedInputs();
    } catch (...) {  // nothing crosses the ABI; a plant that cannot say has not said
      return 0;
    }
  }
  static stylet_status deviceLimits(void* p, stylet_device_limits* out) {
    return guarded(self(p)->last_error, STYLET_INTERNAL_ERROR, [&] {
      if (out == nullptr) throw Error(STYLET_INVALID_INPUT, "device_limits: no output");
      stylet_device_limits limits{};
      limits.struct_size = sizeof(limits);
      const stylet_status status = self(p)->driver->deviceLimits(limits);
      if (status == STYLET_OK) writeSized(limits, *out);
      return status;
    });
  }
};

// The members every API table starts with: versions, names, the key table and the lifetime functions.
template <typename T, typename Api, typename Glue>
Api describedApi(const char* name, const char* description, const char* version) {
  const KeyTable& keys = keyTable<T>();
  Api api{};
  api.abi_version = STYLET_PLUGIN_ABI_VERSION;
  api.struct_size = sizeof(api);
  api.name = name;
  api.description = description;
  api.version = version;
  api.config_keys = keys.data();
  api.config_key_count = keys.size();
  api.config_key_size = sizeof(stylet_config_key);
  api.create = &Glue::create;
  api.destroy = &Glue::destroy;
  api.last_error = &Glue::lastError;
  return api;
}

}  // namespace detail

template <typename T>
stylet_controller_api makeControllerApi(const char* name, const char* description, const char* version) {
  using G = detail::ControllerGlue<T>;
  stylet_controller_api api = detail::describedApi<T, stylet_controller_api, G>(name, description, version);
  api.timing = &G::timing;
  api.reset = &G::reset;
  api.update = &G::update;
  api.status_name = &detail::StatusNames<T>::name;
  api.set_limits = &G::setLimits;
  api.command_sent = &G::commandSent;
  api.set_obstacles = &G::setObstacles;
  return api;
}

template <typename T>
stylet_driver_api makeDriverApi(const char* name, const char* description, const char* version,
                                uint32_t capabilities) {
  using G = detail::DriverGlue<T>;
  stylet_driver_api api = detail::describedApi<T, stylet_driver_api, G>(name, description, version);
  api.capabilities = capabilities;
  api.configure = &G::configure;
  api.activate = &G::activate;
  api.deactivate = &G::deactivate;
  api.cleanup = &G::cleanup;
  api.state = &G::state;
  api.clear_fault = &G::clearFault;
  api.reset = (capabilities & STYLET_DRIVER_CAN_RESET) ? &G::reset : nullptr;
  api.read_measurement = &G::readMeasurement;
  api.write_command = &G::writeCommand;
  api.advance = &G::advance;
  api.release = &G::release;
  api.shape = &G::shape;
  api.articulated_twist = &G::articulatedTwist;
  api.device_limits = &G::deviceLimits;
  api.applied_inputs = &G::appliedInputs;
  return api;
}

}  // namespace stylet::sdk

/// Exports a controller plugin: STYLET_CONTROLLER_PLUGIN(MyController, "name", "what it does", "1.0.0")
#define STYLET_CONTROLLER_PLUGIN(Type, name, description, version)                      \
  extern "C" STYLET_EXPORT const stylet_controller_api* stylet_controller_entry(void) { \
    static const stylet_controller_api api =                                            \
        ::stylet::sdk::makeControllerApi<Type>(name, description, version);             \
    return &api;                                                                        \
  }

/// Exports a driver plugin: STYLET_DRIVER_PLUGIN(MyDriver, "name", "what it is", "1.0.0", capabilities)
#define STYLET_DRIVER_PLUGIN(Type, name, description, version, capabilities)          \
  extern "C" STYLET_EXPORT const stylet_driver_api* stylet_driver_entry(void) {       \
    static const stylet_driver_api api =                                              \
        ::stylet::sdk::makeDriverApi<Type>(name, description, version, capabilities); \
    return &api;                                                                      \
  }
