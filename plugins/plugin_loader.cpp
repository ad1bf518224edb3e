#include "plugins/plugin_loader.hpp"

#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "plugins/abi_conversion.hpp"

namespace stylet {
namespace {

// A loaded plugin library. Libraries stay loaded for the life of the process (dlopen of a loaded one is a
// lookup), so a sweep or the scenario loader that opens the same plugin again and again costs no reload, and
// no code is unmapped while a plugin's static data may still be referenced.
class SharedLibrary final {
 public:
  explicit SharedLibrary(const std::filesystem::path& file) : file_(file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw PluginLoadError(file.string() + ": no such file");
    if (!std::filesystem::is_regular_file(file, ec))
      throw PluginLoadError(file.string() + ": not a regular file");
    static std::mutex mutex;
    static std::map<std::string, void*> loaded;
    const std::string key = std::filesystem::absolute(file, ec).lexically_normal().string();
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = loaded.find(key); it != loaded.end()) {
      handle_ = it->second;
      return;
    }
    handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) {
      const char* reason = dlerror();
      throw PluginLoadError(file.string() + ": cannot load: " + (reason ? reason : "unknown dlopen error"));
    }
    loaded.emplace(key, handle_);
  }
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  void* symbol(const char* name) const {
    dlerror();
    void* address = dlsym(handle_, name);
    if (address == nullptr) throw PluginLoadError(file_.string() + ": missing symbol " + name);
    return address;
  }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  void* handle_ = nullptr;
};

// The compatibility policy of plugin_api.h, rules 1 and 3: same major version, at least the 4.0 members;
// the table is copied into the host's layout, so members the plugin lacks read as NULL.
template <typename Api>
Api checkedApi(const SharedLibrary& library, const Api* api, std::size_t minimum_size) {
  const std::string file = library.file().string();
  if (api == nullptr) throw PluginLoadError(file + ": entry function returned no API");
  if (api->abi_version != STYLET_PLUGIN_ABI_VERSION) {
    throw PluginLoadError(file + ": ABI version " + std::to_string(api->abi_version) + ", host speaks " +
                          std::to_string(STYLET_PLUGIN_ABI_VERSION) +
                          " (rebuild the plugin against this SDK)");
  }
  if (api->struct_size < minimum_size) {
    throw PluginLoadError(file + ": API struct size " + std::to_string(api->struct_size) + ", below the " +
                          std::to_string(minimum_size) + " bytes every ABI " +
                          std::to_string(STYLET_PLUGIN_ABI_VERSION) + " plugin has");
  }
  Api copy{};
  std::memcpy(&copy, api, std::min<std::size_t>(api->struct_size, sizeof(Api)));
  return copy;
}

std::string orEmpty(const char* s) { return s ? s : ""; }

stylet_controller_api controllerApi(const SharedLibrary& library) {
  auto entry = reinterpret_cast<stylet_controller_entry_fn>(library.symbol(STYLET_CONTROLLER_ENTRY));
  const stylet_controller_api api = checkedApi(library, entry(), STYLET_CONTROLLER_API_MIN_SIZE);
  if (!api.create || !api.destroy || !api.timing || !api.reset || !api.update || !api.status_name ||
      !api.last_error) {
    throw PluginLoadError(library.file().string() + ": controller API has a null function");
  }
  return api;
}

stylet_driver_api driverApi(const SharedLibrary& library) {
  auto entry = reinterpret_cast<stylet_driver_entry_fn>(library.symbol(STYLET_DRIVER_ENTRY));
  const stylet_driver_api api = checkedApi(library, entry(), STYLET_DRIVER_API_MIN_SIZE);
  if (!api.create || !api.destroy || !api.configure || !api.activate || !api.deactivate || !api.cleanup ||
      !api.state || !api.clear_fault || !api.read_measurement || !api.write_command || !api.advance ||
      !api.release || !api.last_error) {
    throw PluginLoadError(library.file().string() + ": driver API has a null function");
  }
  if ((api.capabilities & STYLET_DRIVER_CAN_RESET) && api.reset == nullptr)
    throw PluginLoadError(library.file().string() + ": declares STYLET_DRIVER_CAN_RESET without reset()");
  return api;
}

template <typename Api>
void describe(const SharedLibrary& library, const Api& api, PluginInfo& info) {
  info.file = library.file();
  info.name = orEmpty(api.name);
  info.description = orEmpty(api.description);
  info.version = orEmpty(api.version);
  info.abi_version = api.abi_version;
  info.struct_size = api.struct_size;
  try {
    info.keys = readKeyTable(api.config_keys, api.config_key_count, api.config_key_size);
  } catch (const std::invalid_argument& e) {
    throw PluginLoadError(library.file().string() + ": configuration key table: " + e.what());
  }
}

template <typename Api>
void* createInstance(const SharedLibrary& library, const Api& api, const PluginConfiguration& config) {
  char error[1024] = {0};
  void* instance = api.create(config.view(), error, sizeof(error));
  if (instance == nullptr) {
    throw PluginConfigurationRejected(library.file().string(),
                                      error[0] ? std::string(error) : std::string("no reason given"));
  }
  return instance;
}

double hostClockS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class ControllerPlugin final : public TipController {
 public:
  ControllerPlugin(const std::filesystem::path& file, const PluginConfiguration& config)
      : library_(file), api_(controllerApi(library_)), instance_(createInstance(library_, api_, config)) {
    stylet_controller_timing t{};
    t.struct_size = sizeof(t);
    if (api_.timing(instance_, &t) != STYLET_OK) {
      const std::string reason = api_.last_error(instance_);
      api_.destroy(instance_);
      throw PluginLoadError(file.string() + ": timing: " + reason);
    }
    timing_ = {static_cast<int>(t.preview_length), t.prediction_step_s};
  }
  ~ControllerPlugin() override { api_.destroy(instance_); }

  ControllerTiming timing() const override { return timing_; }
  void setLimits(const ActuationLimits& limits) override {
    if (api_.set_limits == nullptr) return;  // a 4.0-4.3 plugin: it plans with its own keys
    stylet_actuation_limits l{};
    l.struct_size = sizeof(l);
    l.max_tension_N = limits.max_tension_N;
    l.max_tension_rate_N_per_s = limits.max_tension_rate_N_per_s;
    l.min_insertion_speed_mm_per_s = limits.min_insertion_speed_mm_per_s;
    l.max_insertion_speed_mm_per_s = limits.max_insertion_speed_mm_per_s;
    check(api_.set_limits(instance_, &l), "set_limits");
  }
  std::optional<std::string> setObstacles(std::shared_ptr<const AnatomyScene> anatomy) override {
    if (api_.set_obstacles == nullptr) return "the plugin (built before ABI 4.5) takes no organs at risk";
    anatomy_ = std::move(anatomy);
    obstacles_.clear();
    for (const OrganAtRisk& organ : anatomy_->organs())
      obstacles_.push_back({organ.name.c_str(), organ.margin_mm + anatomy_->needleRadiusMm(), &organDistance,
                            organ.geometry.get()});
    stylet_obstacles list{};
    list.struct_size = sizeof(list);
    list.obstacle_size = sizeof(stylet_obstacle);
    list.count = static_cast<uint32_t>(obstacles_.size());
    list.obstacles = obstacles_.data();
    const stylet_status status = api_.set_obstacles(instance_, &list);
    if (status == STYLET_NOT_SUPPORTED) return orEmpty(api_.last_error(instance_));
    check(status, "set_obstacles");
    return std::nullopt;
  }
  void reset() override { check(api_.reset(instance_), "reset"); }
  void commandSent(const Command& command) override {
    if (api_.command_sent == nullptr) return;
    const stylet_command c = toAbi(command);
    check(api_.command_sent(instance_, &c), "command_sent");
  }
  Command update(const Measurement& measurement, const Eigen::Matrix3Xd& preview,
                 ControllerReport& report) override {
    const stylet_measurement m = toAbi(measurement);
    stylet_command command{};
    command.struct_size = sizeof(command);
    stylet_controller_report r{};
    r.struct_size = sizeof(r);
    const stylet_status status =
        api_.update(instance_, &m, preview.data(), static_cast<uint32_t>(preview.cols()), &command, &r);
    report.solver_status = r.solver_status;
    report.status_name = orEmpty(api_.status_name(r.solver_status));
    report.iterations = r.iterations;
    report.cost = r.cost;
    report.tensions_unreachable = (r.flags & STYLET_REPORT_TENSIONS_UNREACHABLE) != 0;
    report.tension_saturated = (r.flags & STYLET_REPORT_TENSION_SATURATED) != 0;
    report.solver_failed = (r.flags & STYLET_REPORT_SOLVER_FAILED) != 0;
    check(status, "update");
    return fromAbi(command);
  }

 private:
  void check(stylet_status status, const char* call) const {
    if (status != STYLET_OK) {
      throw ControllerError(library_.file().filename().string() + " " + call + ": " +
                            orEmpty(api_.last_error(instance_)));
    }
  }
  // stylet_obstacle's distance: the organ's geometry, which the scene kept here keeps alive.
  static stylet_status organDistance(const void* context, const double point_mm[3], double* distance_mm,
                                     double gradient[3]) {
    const Eigen::Vector3d point(point_mm[0], point_mm[1], point_mm[2]);
    if (!point.allFinite()) return STYLET_INVALID_INPUT;
    const SignedDistance d = static_cast<const OrganGeometry*>(context)->toPoint(point);
    *distance_mm = d.distance_mm;
    for (int i = 0; i < 3; ++i) gradient[i] = d.gradient[i];
    return STYLET_OK;
  }

  SharedLibrary library_;
  stylet_controller_api api_;
  void* instance_;
  ControllerTiming timing_;
  std::shared_ptr<const AnatomyScene> anatomy_;
  std::vector<stylet_obstacle> obstacles_;
};

class DriverPlugin final : public PlantDriver {
 public:
  DriverPlugin(const std::filesystem::path& file, const PluginConfiguration& config)
      : library_(file), api_(driverApi(library_)), instance_(createInstance(library_, api_, config)) {}
  ~DriverPlugin() override { api_.destroy(instance_); }

  PlantCapabilities capabilities() const override {
    const uint32_t c = api_.capabilities;
    return {(c & STYLET_DRIVER_SIMULATED) != 0, (c & STYLET_DRIVER_HARDWARE) != 0,
            (c & STYLET_DRIVER_CAN_RESET) != 0, (c & STYLET_DRIVER_NEEDS_HOMING) != 0};
  }
  void configure() override { check(api_.configure(instance_), "configure"); }
  void activate() override { check(api_.activate(instance_), "activate"); }
  void deactivate() override {
    if (api_.state(instance_) == STYLET_DRIVER_ACTIVE) check(api_.deactivate(instance_), "deactivate");
  }
  void cleanup() override {
    if (api_.state(instance_) == STYLET_DRIVER_INACTIVE) check(api_.cleanup(instance_), "cleanup");
  }
  void clearFault() override { check(api_.clear_fault(instance_), "clear_fault"); }
  void reset() override {
    if (api_.reset == nullptr) throw PlantError(name() + ": cannot reset itself (a person must home it)");
    check(api_.reset(instance_), "reset");
  }
  Measurement readMeasurement() override {
    stylet_measurement m{};
    m.struct_size = sizeof(m);
    check(api_.read_measurement(instance_, &m), "read_measurement");
    const uint32_t needed = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION;
    if ((m.valid_fields & needed) != needed) throw PlantError(name() + ": measurement without tip position");
    Measurement out = fromAbi(m);
    if ((m.valid_fields & STYLET_MEASURED_HOST_TIME) == 0) out.host_time_s = hostClockS();
    return out;
  }
  void writeCommand(const Command& command) override {
    stylet_command c = toAbi(command);
    // Callers that drive the plant directly (calibrate, compare) leave numbering to the host.
    if (c.sequence == 0) c.sequence = last_sequence_ + 1;
    check(api_.write_command(instance_, &c), "write_command");
    last_sequence_ = c.sequence;
  }
  void advance(double duration_s) override { check(api_.advance(instance_, duration_s), "advance"); }
  void release() override { check(api_.release(instance_), "release"); }
  bool readShape(PlantShape& shape) override;
  std::vector<double> articulatedTwist() override;
  std::optional<AppliedInputs> appliedInputs() const override {
    if (api_.applied_inputs == nullptr) return std::nullopt;
    const uint32_t bits = api_.applied_inputs(instance_);
    if (bits == 0) return std::nullopt;
    return AppliedInputs{(bits & STYLET_APPLIES_VIRTUAL_INPUTS) != 0, (bits & STYLET_APPLIES_TENSIONS) != 0};
  }
  std::optional<DeviceLimits> deviceLimits() override {
    if (api_.device_limits == nullptr) return std::nullopt;
    stylet_device_limits l{};
    l.struct_size = sizeof(l);
    const stylet_status status = api_.device_limits(instance_, &l);
    if (status == STYLET_NOT_SUPPORTED) return std::nullopt;
    check(status, "device_limits");
    DeviceLimits limits{l.max_tension_N, l.max_insertion_speed_mm_per_s, l.min_insertion_speed_mm_per_s,
                        l.max_depth_mm};
    // A 4.0-4.3 driver leaves the rate zero (the host zero-fills): none said.
    if (STYLET_HAS_MEMBER(&l, stylet_device_limits, max_tension_rate_N_per_s) &&
        l.max_tension_rate_N_per_s > 0.0)
      limits.max_tension_rate_N_per_s = l.max_tension_rate_N_per_s;
    return limits;
  }

 private:
  std::string name() const { return library_.file().filename().string(); }
  void check(stylet_status status, const char* call) const {
    if (status != STYLET_OK)
      throw PlantError(name() + " " + call + ": " + orEmpty(api_.last_error(instance_)));
  }
  SharedLibrary library_;
  stylet_driver_api api_;
  void* instance_;
  uint64_t last_sequence_ = 0;
  // Reused between calls; grown when the plant reports more than they hold.
  std::vector<double> centerline_, tendon_points_, twist_;
  std::vector<stylet_shape_body> bodies_;
  std::vector<uint32_t> tendon_counts_;
};

bool DriverPlugin::readShape(PlantShape& shape) {
  shape.clear();
  if (api_.shape == nullptr) return false;
  stylet_shape s{};
  for (int attempt = 0; attempt < 3; ++attempt) {
    s = stylet_shape{};
    s.struct_size = sizeof(s);
    s.body_size = sizeof(stylet_shape_body);
    s.centerline_mm = centerline_.data();
    s.centerline_capacity = static_cast<uint32_t>(centerline_.size() / 3);
    s.bodies = bodies_.data();
    s.body_capacity = static_cast<uint32_t>(bodies_.size());
    s.tendon_point_counts = tendon_counts_.data();
    s.tendon_capacity = static_cast<uint32_t>(tendon_counts_.size());
    s.tendon_points_mm = tendon_points_.data();
    s.tendon_point_capacity = static_cast<uint32_t>(tendon_points_.size() / 3);
    const stylet_status status = api_.shape(instance_, &s);
    if (status == STYLET_NOT_SUPPORTED) return false;
    if (status == STYLET_OK) break;
    if (status != STYLET_BUFFER_TOO_SMALL) check(status, "shape");
    centerline_.resize(3 * static_cast<std::size_t>(s.centerline_count));
    bodies_.resize(s.body_count);
    tendon_counts_.resize(s.tendon_count);
    tendon_points_.resize(3 * static_cast<std::size_t>(s.tendon_point_total));
    if (attempt == 2) throw PlantError(name() + " shape: the required sizes keep changing");
  }
  for (uint32_t i = 0; i < s.centerline_count; ++i)
    shape.centerline_mm.emplace_back(centerline_.data() + 3 * i);
  shape.centerline_radius_mm = s.centerline_radius_mm;
  for (uint32_t i = 0; i < s.body_count; ++i) {
    const stylet_shape_body& b = bodies_[i];
    ShapeBody body;
    body.position_mm = Eigen::Vector3d(b.position_mm);
    body.orientation =
        Eigen::Quaterniond(b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]);
    body.length_mm = b.length_mm;
    body.radius_mm = b.radius_mm;
    body.kind = b.kind == STYLET_BODY_DISK ? ShapeBody::Kind::disk : ShapeBody::Kind::link;
    shape.bodies.push_back(body);
  }
  std::size_t next = 0;
  for (uint32_t t = 0; t < s.tendon_count; ++t) {
    auto& route = shape.tendons_mm.emplace_back();
    for (uint32_t k = 0; k < tendon_counts_[t] && next < s.tendon_point_total; ++k, ++next)
      route.emplace_back(tendon_points_.data() + 3 * next);
  }
  return true;
}

std::vector<double> DriverPlugin::articulatedTwist() {
  if (api_.articulated_twist == nullptr) return {};
  for (int attempt = 0; attempt < 3; ++attempt) {
    uint32_t count = 0;
    const stylet_status status =
        api_.articulated_twist(instance_, twist_.data(), static_cast<uint32_t>(twist_.size()), &count);
    if (status == STYLET_NOT_SUPPORTED) return {};
    if (status == STYLET_OK) return {twist_.begin(), twist_.begin() + count};
    if (status != STYLET_BUFFER_TOO_SMALL) check(status, "articulated_twist");
    twist_.resize(count);
  }
  throw PlantError(name() + " articulated_twist: the required size keeps changing");
}

bool looksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

std::filesystem::path executableDirectory() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

PluginInfo inspect(const SharedLibrary& library, PluginKind kind) {
  PluginInfo info;
  info.kind = kind;
  if (kind == PluginKind::controller) {
    describe(library, controllerApi(library), info);
  } else {
    const stylet_driver_api api = driverApi(library);
    describe(library, api, info);
    info.capabilities = api.capabilities;
  }
  return info;
}

}  // namespace

std::string_view pluginKindName(PluginKind kind) {
  return kind == PluginKind::controller ? "controller" : "driver";
}

std::string pluginFileName(PluginKind kind, const std::string& name) {
  return "libstylet_" + std::string(pluginKindName(kind)) + "_" + name + ".so";
}

namespace {

std::vector<std::filesystem::path>& hostDirectories() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}

}  // namespace

void addPluginSearchDirectory(const std::filesystem::path& dir) { hostDirectories().push_back(dir); }

std::vector<std::filesystem::path> pluginSearchDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("STYLET_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':')) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  const std::filesystem::path exe = executableDirectory();
  std::vector<std::filesystem::path> defaults = hostDirectories();
  for (const std::filesystem::path& dir :
       {exe, exe.empty() ? std::filesystem::path() : (exe / STYLET_RELATIVE_PLUGIN_DIR).lexically_normal(),
        std::filesystem::path(STYLET_BUILD_PLUGIN_DIR), std::filesystem::path(STYLET_INSTALL_PLUGIN_DIR)})
    defaults.push_back(dir);
  for (const std::filesystem::path& dir : defaults) {
    bool seen = false;
    for (const auto& d : dirs) seen = seen || d == dir;
    if (!dir.empty() && !seen) dirs.push_back(dir);
  }
  return dirs;
}

std::filesystem::path locatePlugin(PluginKind kind, const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return name_or_path;
  const std::string file = pluginFileName(kind, name_or_path);
  std::string searched;
  for (const auto& dir : pluginSearchDirectories()) {
    std::error_code ec;
    if (std::filesystem::exists(dir / file, ec)) return dir / file;
    searched += (searched.empty() ? "" : ", ") + dir.string();
  }
  throw PluginLoadError(file + ": not found in " + searched + " (set STYLET_PLUGIN_PATH)");
}

PluginInfo inspectPlugin(PluginKind kind, const std::string& name_or_path) {
  const SharedLibrary library(locatePlugin(kind, name_or_path));
  return inspect(library, kind);
}

std::unique_ptr<TipController> loadControllerPlugin(const std::string& name_or_path,
                                                    const PluginConfiguration& config) {
  return std::make_unique<ControllerPlugin>(locatePlugin(PluginKind::controller, name_or_path), config);
}

std::unique_ptr<PlantDriver> loadDriverPlugin(const std::string& name_or_path,
                                              const PluginConfiguration& config) {
  return std::make_unique<DriverPlugin>(locatePlugin(PluginKind::driver, name_or_path), config);
}

std::vector<PluginListing> discoverPlugins() {
  std::vector<PluginListing> listings;
  std::set<std::string> seen;  // a file name found earlier in the search order shadows later ones
  for (const auto& dir : pluginSearchDirectories()) {
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(dir, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
      const std::string file = it->path().filename().string();
      if (file.rfind("libstylet_", 0) != 0 || it->path().extension() != ".so" || !seen.insert(file).second)
        continue;
      PluginListing listing;
      listing.info.file = it->path();
      listing.info.kind =
          file.rfind("libstylet_driver_", 0) == 0 ? PluginKind::driver : PluginKind::controller;
      try {
        const SharedLibrary library(it->path());
        listing.info = inspect(library, listing.info.kind);
        listing.usable = true;
      } catch (const PluginLoadError& e) {
        listing.refusal = e.what();
      }
      listings.push_back(std::move(listing));
    }
  }
  return listings;
}

}  // namespace stylet
