#pragma once
/// @file
/// The C++ side of the stylet plugin SDK, header-only over stylet/plugin_api.h: declaring configuration keys,
/// reading the resolved configuration, and the entry-point boilerplate for controller and driver plugins
/// (STYLET_CONTROLLER_PLUGIN, STYLET_DRIVER_PLUGIN). A plugin written with it needs nothing else of stylet.
///
/// A controller derives from stylet::sdk::Controller, a driver from stylet::sdk::Driver; each has a
/// constructor taking `const stylet::sdk::Config&` and a static `void declareKeys(stylet::sdk::KeyTable&)`.
/// Throw stylet::sdk::Error (or any std::exception) to fail a call: the glue turns it into a status and a
/// one-line reason, since no exception may cross the C ABI.

#include <stylet/plugin_api.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <initializer_list>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace stylet::sdk {

/// A failed call with the status the glue returns for it.
class Error : public std::runtime_error {
 public:
  Error(stylet_status status, const std::string& what) : std::runtime_error(what), status_(status) {}
  stylet_status status() const { return status_; }

 private:
  stylet_status status_;
};

/// Copies a struct the other side allocated into a full, zero-filled one of this header's version, reading
/// only what its struct_size covers (compatibility rule 4).
template <typename T>
T readSized(const T& given) {
  T full{};
  std::memcpy(&full, &given, std::min<std::size_t>(given.struct_size, sizeof(T)));
  full.struct_size = sizeof(T);
  return full;
}

/// Writes value into a struct the other side allocated, no further than its struct_size.
template <typename T>
void writeSized(const T& value, T& out) {
  const uint32_t size = out.struct_size;
  std::memcpy(&out, &value, std::min<std::size_t>(size, sizeof(T)));
  out.struct_size = size;
}

inline void copyErrorText(const std::string& message, char* error, std::size_t capacity) {
  if (error == nullptr || capacity == 0) return;
  const std::size_t n = std::min(message.size(), capacity - 1);
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

// ---- Declaring keys ----

/// One key being declared; setters chain: keys.number("gain", "1/s", "2", "Steering gain.").above(0).
class KeyBuilder {
 public:
  KeyBuilder(stylet_config_key& key) : key_(key) {}
  KeyBuilder& atLeast(double minimum) {
    key_.minimum = minimum;
    key_.flags &= ~static_cast<uint32_t>(STYLET_KEY_MINIMUM_EXCLUSIVE);
    return *this;
  }
  KeyBuilder& above(double minimum) {
    key_.minimum = minimum;
    key_.flags |= STYLET_KEY_MINIMUM_EXCLUSIVE;
    return *this;
  }
  KeyBuilder& atMost(double maximum) {
    key_.maximum = maximum;
    key_.flags &= ~static_cast<uint32_t>(STYLET_KEY_MAXIMUM_EXCLUSIVE);
    return *this;
  }
  KeyBuilder& below(double maximum) {
    key_.maximum = maximum;
    key_.flags |= STYLET_KEY_MAXIMUM_EXCLUSIVE;
    return *this;
  }
  KeyBuilder& required() {
    key_.flags |= STYLET_KEY_REQUIRED;
    return *this;
  }
  KeyBuilder& allowInfinity() {
    key_.flags |= STYLET_KEY_ALLOW_INFINITY;
    return *this;
  }

 private:
  stylet_config_key& key_;
};

/// The keys a plugin declares, with storage for their strings. Build it once (a function-local static).
class KeyTable {
 public:
  KeyBuilder number(const std::string& path, const std::string& unit, const std::string& default_yaml,
                    const std::string& doc) {
    return add(STYLET_KEY_NUMBER, path, unit, default_yaml, doc);
  }
  KeyBuilder integer(const std::string& path, const std::string& default_yaml, const std::string& doc) {
    return add(STYLET_KEY_INTEGER, path, "", default_yaml, doc);
  }
  KeyBuilder text(const std::string& path, const std::string& default_yaml, const std::string& doc) {
    return add(STYLET_KEY_TEXT, path, "", default_yaml, doc);
  }
  KeyBuilder boolean(const std::string& path, const std::string& default_yaml, const std::string& doc) {
    return add(STYLET_KEY_BOOLEAN, path, "", default_yaml, doc);
  }
  KeyBuilder file(const std::string& path, const std::string& default_yaml, const std::string& doc) {
    return add(STYLET_KEY_FILE, path, "", default_yaml, doc);
  }
  KeyBuilder choice(const std::string& path, const std::vector<std::string>& choices,
                    const std::string& default_yaml, const std::string& doc) {
    std::string joined;
    for (const auto& c : choices) joined += (joined.empty() ? "" : "|") + c;
    KeyBuilder b = add(STYLET_KEY_CHOICE, path, "", default_yaml, doc);
    keys_.back().choices = keep(joined);
    return b;
  }
  KeyBuilder vector3(const std::string& path, const std::string& unit, const std::string& default_yaml,
                     const std::string& doc) {
    return add(STYLET_KEY_VECTOR3, path, unit, default_yaml, doc);
  }
  KeyBuilder numberOrVector3(const std::string& path, const std::string& unit,
                             const std::string& default_yaml, const std::string& doc) {
    return add(STYLET_KEY_NUMBER_OR_VECTOR3, path, unit, default_yaml, doc);
  }
  KeyBuilder numberList(const std::string& path, const std::string& unit, const std::string& default_yaml,
                        const std::string& doc) {
    return add(STYLET_KEY_NUMBER_LIST, path, unit, default_yaml, doc);
  }
  KeyBuilder pointList(const std::string& path, uint32_t row_width, const std::string& unit,
                       const std::string& default_yaml, const std::string& doc) {
    KeyBuilder b = add(STYLET_KEY_POINT_LIST, path, unit, default_yaml, doc);
    keys_.back().row_width = row_width;
    return b;
  }

  const stylet_config_key* data() const { return keys_.data(); }
  uint32_t size() const { return static_cast<uint32_t>(keys_.size()); }

 private:
  KeyBuilder add(stylet_key_type type, const std::string& path, const std::string& unit,
                 const std::string& default_yaml, const std::string& doc) {
    stylet_config_key key{};
    key.path = keep(path);
    key.type = static_cast<uint32_t>(type);
    key.unit = keep(unit);
    key.default_yaml = keep(default_yaml);
    key.doc = keep(doc);
    key.minimum = -std::numeric_limits<double>::infinity();
    key.maximum = std::numeric_limits<double>::infinity();
    key.choices = keep("");
    keys_.push_back(key);
    return KeyBuilder(keys_.back());
  }
  const char* keep(const std::string& s) { return strings_.emplace_back(s).c_str(); }

  std::deque<std::string> strings_;  // a deque never moves what it holds
  std::vector<stylet_config_key> keys_;
};

/// Formats a number as YAML for a default, so a plugin can take its defaults from its C++ structs.
inline std::string yamlNumber(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[32];
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(buffer, sizeof(buffer), "%.0f", value);
    return buffer;
  }
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  // Shortest text that reads back as the same double.
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof(shorter), "%.*g", digits, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buffer;
}
inline std::string yamlList(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "[" : ", ") + yamlNumber(v);
  return text + "]";
}
/// One number when all three are equal (for STYLET_KEY_NUMBER_OR_VECTOR3), else a list.
inline std::string yamlVector3(double x, double y, double z) {
  return x == y && y == z ? yamlNumber(x) : yamlList({x, y, z});
}

// ---- Reading the resolved configuration ----

/// The resolved configuration create() receives. Every declared key with a default is present; the host
/// has checked types and ranges, so these readers fail only on a key the plugin did not declare.
class Config {
 public:
  explicit Config(const stylet_config* config) {
    if (config == nullptr) throw Error(STYLET_INVALID_CONFIG, "no configuration");
    config_ = readSized(*config);
  }
  bool has(const std::string& path) const { return find(path) != nullptr; }
  double number(const std::string& path) const { return numbers(path, 1)[0]; }
  long long integer(const std::string& path) const { return static_cast<long long>(number(path)); }
  bool boolean(const std::string& path) const { return number(path) != 0.0; }
  std::array<double, 3> vector3(const std::string& path) const {
    const std::vector<double> v = numbers(path, 3);
    return {v[0], v[1], v[2]};
  }
  /// All numbers of a list key (a point list row after row); `expected` > 0 checks the count.
  std::vector<double> numbers(const std::string& path, std::size_t expected = 0) const {
    const stylet_config_value& v = get(path);
    if (v.numbers == nullptr || (expected > 0 && v.count != expected))
      throw Error(STYLET_INVALID_CONFIG, path + ": expected " + std::to_string(expected) + " number(s)");
    return {v.numbers, v.numbers + v.count};
  }
  std::string text(const std::string& path) const {
    const stylet_config_value& v = get(path);
    if (v.text == nullptr) throw Error(STYLET_INVALID_CONFIG, path + ": expected text");
    return v.text;
  }
  /// The same resolved section as YAML text, for plugins that prefer their own parser.
  std::string yaml() const { return config_.yaml ? config_.yaml : ""; }
  /// How often the host calls update() or advance() [s].
  double loopPeriodS() const { return config_.loop_period_s; }

 private:
  const stylet_config_value* find(const std::string& path) const {
    for (uint32_t i = 0; i < config_.value_count; ++i) {
      if (config_.values[i].path != nullptr && path == config_.values[i].path) return &config_.values[i];
    }
    return nullptr;
  }
  const stylet_config_value& get(const std::string& path) const {
    const stylet_config_value* v = find(path);
    if (v == nullptr) throw Error(STYLET_INVALID_CONFIG, path + ": missing");
    return *v;
  }
  stylet_config config_{};
};

// ---- Controllers ----

struct ControllerTiming {
  uint32_t preview_length = 1;
  double prediction_step_s = 0.0;  ///< > 0
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerTiming timing() const = 0;
  virtual void reset() {}
  /// preview: timing().preview_length points, 3 doubles each. command and report come zeroed.
  virtual void update(const stylet_measurement& measurement, const double* preview_mm, uint32_t preview_count,
                      stylet_command& command, stylet_controller_report& report) = 0;
};

// ---- Drivers ----

/// Writes a shape into the caller's buffers as far as they reach, counting everything (rule: the required
/// counts come back even when the buffers are too small).
class ShapeWriter {
 public:
  explicit ShapeWriter(stylet_shape& shape) : shape_(shape) {
    shape_.centerline_count = shape_.body_count = shape_.tendon_count = shape_.tendon_point_total = 0;
  }
  void centerlineRadius(double radius_mm) { shape_.centerline_radius_mm = radius_mm; }
  void centerlinePoint(double x, double y, double z) {
    put(shape_.centerline_mm, shape_.centerline_capacity, shape_.centerline_count, x, y, z);
  }
  void body(const stylet_shape_body& body) {
    if (shape_.body_count < shape_.body_capacity && shape_.bodies != nullptr &&
        shape_.body_size >= sizeof(stylet_shape_body)) {
      auto* slot = reinterpret_cast<unsigned char*>(shape_.bodies) +
                   static_cast<std::size_t>(shape_.body_count) * shape_.body_size;
      std::memcpy(slot, &body, sizeof(body));
    }
    ++shape_.body_count;
  }
  void beginTendon() {
    if (shape_.tendon_count < shape_.tendon_capacity && shape_.tendon_point_counts != nullptr)
      shape_.tendon_point_counts[shape_.tendon_count] = 0;
    ++shape_.tendon_count;
  }
  void tendonPoint(double x, double y, double z) {
    put(shape_.tendon_points_mm, shape_.tendon_point_capacity, shape_.tendon_point_total, x, y, z);
    const uint32_t t = shape_.tendon_count - 1;
    if (shape_.tendon_count > 0 && t < shape_.tendon_capacity && shape_.tendon_point_counts != nullptr)
      ++shape_.tendon_point_counts[t];
  }
  stylet_status finish() const {
    const bool fits = shape_.centerline_count <= shape_.centerline_capacity &&
                      shape_.body_count <= shape_.body_capacity &&
                      shape_.tendon_count <= shape_.tendon_capacity &&
                      shape_.tendon_point_total <= shape_.tendon_point_capacity;
    return fits ? STYLET_OK : STYLET_BUFFER_TOO_SMALL;
  }

 private:
  static void put(double* buffer, uint32_t capacity, uint32_t& count, double x, double y, double z) {
    if (count < capacity && buffer != nullptr) {
      buffer[3 * count] = x;
      buffer[3 * count + 1] = y;
      buffer[3 * count + 2] = z;
    }
    ++count;
  }
  stylet_shape& shape_;
};

/// A plant or device. The glue runs the lifecycle, checks command sequence numbers and expiry, and turns
/// every exception into the FAULT state with its reason; a driver implements only what it does.
class Driver {
 public:
  virtual ~Driver() = default;
  virtual void configure() {}
  virtual void activate() {}
  /// Leaving ACTIVE: by default the safe stop.
  virtual void deactivate() { release(); }
  virtual void cleanup() {}
  virtual void clearFault() {}
  /// Only for drivers declared with STYLET_DRIVER_CAN_RESET.
  virtual void reset() { throw Error(STYLET_NOT_SUPPORTED, "reset: not supported"); }
  /// The driver's clock [s], for command expiry.
  virtual double clockS() const = 0;
  /// Fill the measurement's values and valid_fields; the glue sets struct_size and the sequence numbers.
  virtual void read(stylet_measurement& measurement) = 0;
  virtual void write(const stylet_command& command) = 0;
  virtual void advance(double duration_s) = 0;
  virtual void release() = 0;
  virtual stylet_status shape(stylet_shape&) { return STYLET_NOT_SUPPORTED; }
  virtual stylet_status articulatedTwist(double*, uint32_t, uint32_t*) { return STYLET_NOT_SUPPORTED; }
  /// Hardware: the limits the device reported (fill the values; the glue sets struct_size).
  virtual stylet_status deviceLimits(stylet_device_limits&) { return STYLET_NOT_SUPPORTED; }
};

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
