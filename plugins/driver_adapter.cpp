#include "plugins/driver_adapter.hpp"

#include <algorithm>

#include "plugins/plugin_guard.hpp"

namespace stylet {
namespace {

struct DriverInstance {
  std::unique_ptr<PlantDriver> plant;
  std::string last_error;
};

// One factory per process is enough: each driver plugin is its own shared library.
PlantFactory g_factory = nullptr;

DriverInstance* self(void* instance) { return static_cast<DriverInstance*>(instance); }

template <typename Body>
stylet_status forward(void* instance, Body&& body) {
  DriverInstance* driver = self(instance);
  return guardedCall(driver->last_error, STYLET_DEVICE_FAILURE, [&] {
    body(*driver->plant);
    return STYLET_OK;
  });
}

void* create(const char* config_text, char* error, size_t capacity) {
  return guardedCreate(error, capacity, [&] {
    try {
      return new DriverInstance{g_factory(parseConfigText(config_text)), {}};
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("plant: ") + e.what());
    }
  });
}

void destroy(void* instance) { delete self(instance); }

stylet_status reset(void* instance) {
  return forward(instance, [](PlantDriver& p) { p.reset(); });
}

stylet_status readMeasurement(void* instance, stylet_measurement* out) {
  return forward(instance, [&](PlantDriver& p) { *out = toAbi(p.readMeasurement()); });
}

stylet_status writeCommand(void* instance, const stylet_command* command) {
  return forward(instance, [&](PlantDriver& p) { p.writeCommand(fromAbi(*command)); });
}

stylet_status advance(void* instance, double duration_s) {
  return forward(instance, [&](PlantDriver& p) { p.advance(duration_s); });
}

stylet_status release(void* instance) {
  return forward(instance, [](PlantDriver& p) { p.release(); });
}

uint32_t centerline(void* instance, double* points_mm, uint32_t capacity) {
  try {
    const std::vector<Eigen::Vector3d> points = self(instance)->plant->centerline();
    const std::size_t n = std::min<std::size_t>(points.size(), capacity);
    const std::size_t first = points.size() - n;  // keep the tip end
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) points_mm[3 * i + static_cast<std::size_t>(a)] = points[first + i](a);
    }
    return static_cast<uint32_t>(n);
  } catch (...) {
    return 0;
  }
}

uint32_t articulatedTwist(void* instance, double* twist_rad, uint32_t capacity) {
  try {
    const std::vector<double> twist = self(instance)->plant->articulatedTwist();
    const std::size_t n = std::min<std::size_t>(twist.size(), capacity);
    std::copy_n(twist.begin(), n, twist_rad);
    return static_cast<uint32_t>(n);
  } catch (...) {
    return 0;
  }
}

const char* lastError(const void* instance) {
  return static_cast<const DriverInstance*>(instance)->last_error.c_str();
}

}  // namespace

void fillDriverApi(stylet_driver_api& api, const char* name, const char* description, PlantFactory factory) {
  g_factory = factory;
  api = stylet_driver_api{STYLET_PLUGIN_ABI_VERSION,
                          sizeof(stylet_driver_api),
                          name,
                          description,
                          &create,
                          &destroy,
                          &reset,
                          &readMeasurement,
                          &writeCommand,
                          &advance,
                          &release,
                          &centerline,
                          &lastError,
                          &articulatedTwist};
}

stylet_measurement toAbi(const Measurement& m) {
  stylet_measurement out{};
  out.time_s = m.time_s;
  for (int i = 0; i < 3; ++i) {
    out.tip_position_mm[i] = m.tip_position_mm(i);
    out.tip_direction[i] = m.tip_direction(i);
    out.tendon_tension_N[i] = m.tendon_tensions_N(i);
  }
  out.stage_position_mm = m.stage_position_mm;
  out.insertion_force_N = m.insertion_force_N;
  out.valid_fields = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION |
                     STYLET_MEASURED_STAGE_POSITION |
                     (m.has_tendon_tensions ? static_cast<uint32_t>(STYLET_MEASURED_TENDON_TENSIONS) : 0u) |
                     (m.has_insertion_force ? static_cast<uint32_t>(STYLET_MEASURED_INSERTION_FORCE) : 0u);
  return out;
}

Measurement fromAbi(const stylet_measurement& m) {
  Measurement out;
  out.time_s = m.time_s;
  out.tip_position_mm = Eigen::Vector3d(m.tip_position_mm);
  out.tip_direction = Eigen::Vector3d(m.tip_direction);
  out.tendon_tensions_N = Eigen::Vector3d(m.tendon_tension_N);
  out.stage_position_mm = m.stage_position_mm;
  out.has_tendon_tensions = (m.valid_fields & STYLET_MEASURED_TENDON_TENSIONS) != 0;
  out.has_insertion_force = (m.valid_fields & STYLET_MEASURED_INSERTION_FORCE) != 0;
  if (out.has_insertion_force) out.insertion_force_N = m.insertion_force_N;
  return out;
}

stylet_command toAbi(const Command& c) {
  stylet_command out{};
  out.insertion_speed_mm_per_s = c.virtual_input(0);
  out.bend_rate_rad_per_s[0] = c.virtual_input(1);
  out.bend_rate_rad_per_s[1] = c.virtual_input(2);
  for (int i = 0; i < 3; ++i) out.tendon_tension_N[i] = c.tendon_tensions_N(i);
  return out;
}

Command fromAbi(const stylet_command& c) {
  Command out;
  out.virtual_input << c.insertion_speed_mm_per_s, c.bend_rate_rad_per_s[0], c.bend_rate_rad_per_s[1];
  out.tendon_tensions_N = Eigen::Vector3d(c.tendon_tension_N);
  return out;
}

}  // namespace stylet
