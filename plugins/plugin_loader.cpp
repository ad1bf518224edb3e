#include "plugins/plugin_loader.hpp"

#include <dlfcn.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "plugins/driver_adapter.hpp"
#include "plugins/stylet_plugin_api.h"

namespace stylet {
namespace {

// Owns a dlopen handle; closing it last, after the plugin's instance is destroyed.
class SharedLibrary final {
 public:
  explicit SharedLibrary(const std::filesystem::path& file) : file_(file) {
    if (!std::filesystem::exists(file)) throw PluginLoadError(file.string() + ": no such file");
    handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) {
      const char* reason = dlerror();
      throw PluginLoadError(file.string() + ": cannot load: " + (reason ? reason : "unknown dlopen error"));
    }
  }
  ~SharedLibrary() {
    if (handle_) dlclose(handle_);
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

template <typename Api>
const Api* checkedApi(const SharedLibrary& library, const Api* api) {
  const std::string file = library.file().string();
  if (api == nullptr) throw PluginLoadError(file + ": entry function returned no API");
  if (api->abi_version != STYLET_PLUGIN_ABI_VERSION) {
    throw PluginLoadError(file + ": ABI version " + std::to_string(api->abi_version) + ", host expects " +
                          std::to_string(STYLET_PLUGIN_ABI_VERSION));
  }
  if (api->struct_size != sizeof(Api)) {
    throw PluginLoadError(file + ": API struct size " + std::to_string(api->struct_size) + ", host expects " +
                          std::to_string(sizeof(Api)));
  }
  return api;
}

const stylet_controller_api* controllerApi(const SharedLibrary& library) {
  auto entry = reinterpret_cast<stylet_controller_entry_fn>(library.symbol(STYLET_CONTROLLER_ENTRY));
  const stylet_controller_api* api = checkedApi(library, entry());
  if (!api->create || !api->destroy || !api->preview_length || !api->reset || !api->update ||
      !api->status_name || !api->last_error) {
    throw PluginLoadError(library.file().string() + ": controller API has a null function");
  }
  return api;
}

const stylet_driver_api* driverApi(const SharedLibrary& library) {
  auto entry = reinterpret_cast<stylet_driver_entry_fn>(library.symbol(STYLET_DRIVER_ENTRY));
  const stylet_driver_api* api = checkedApi(library, entry());
  if (!api->create || !api->destroy || !api->reset || !api->read_measurement || !api->write_command ||
      !api->advance || !api->release || !api->last_error) {
    throw PluginLoadError(library.file().string() + ": driver API has a null function");
  }
  return api;
}

template <typename Api>
void* createInstance(const SharedLibrary& library, const Api* api, const std::string& config_text) {
  char error[1024] = {0};
  void* instance = api->create(config_text.c_str(), error, sizeof(error));
  if (instance == nullptr) {
    throw PluginLoadError(library.file().string() + ": rejected its configuration: " +
                          (error[0] ? std::string(error) : std::string("no reason given")));
  }
  return instance;
}

class ControllerPlugin final : public TipController {
 public:
  ControllerPlugin(const std::filesystem::path& file, const std::string& config_text)
      : library_(file),
        api_(controllerApi(library_)),
        instance_(createInstance(library_, api_, config_text)) {
    preview_length_ = static_cast<int>(api_->preview_length(instance_));
  }
  ~ControllerPlugin() override { api_->destroy(instance_); }

  int previewLength() const override { return preview_length_; }
  void reset() override { check(api_->reset(instance_), "reset"); }
  Command update(const Measurement& measurement, const Eigen::Matrix3Xd& preview,
                 ControllerReport& report) override {
    const stylet_measurement m = toAbi(measurement);
    stylet_command command{};
    stylet_controller_report r{};
    const stylet_status status =
        api_->update(instance_, &m, preview.data(), static_cast<uint32_t>(preview.cols()), &command, &r);
    report.solver_status = r.solver_status;
    report.status_name = api_->status_name(r.solver_status);
    report.iterations = r.iterations;
    report.cost = r.cost;
    report.tensions_unreachable = (r.flags & STYLET_REPORT_TENSIONS_UNREACHABLE) != 0;
    report.tension_saturated = (r.flags & STYLET_REPORT_TENSION_SATURATED) != 0;
    check(status, "update");
    return fromAbi(command);
  }

 private:
  void check(stylet_status status, const char* call) const {
    if (status != STYLET_OK) {
      throw ControllerError(library_.file().filename().string() + " " + call + ": " +
                            api_->last_error(instance_));
    }
  }
  SharedLibrary library_;
  const stylet_controller_api* api_;
  void* instance_;
  int preview_length_ = 1;
};

class DriverPlugin final : public PlantDriver {
 public:
  DriverPlugin(const std::filesystem::path& file, const std::string& config_text)
      : library_(file), api_(driverApi(library_)), instance_(createInstance(library_, api_, config_text)) {}
  ~DriverPlugin() override { api_->destroy(instance_); }

  void reset() override { check(api_->reset(instance_), "reset"); }
  Measurement readMeasurement() override {
    stylet_measurement m{};
    check(api_->read_measurement(instance_, &m), "read_measurement");
    const uint32_t needed = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION;
    if ((m.valid_fields & needed) != needed) throw PlantError(name() + ": measurement without tip position");
    return fromAbi(m);
  }
  void writeCommand(const Command& command) override {
    const stylet_command c = toAbi(command);
    check(api_->write_command(instance_, &c), "write_command");
  }
  void advance(double duration_s) override { check(api_->advance(instance_, duration_s), "advance"); }
  void release() noexcept override { api_->release(instance_); }
  std::vector<Eigen::Vector3d> centerline() override {
    if (api_->centerline == nullptr) return {};
    buffer_.resize(3 * 4096);
    const uint32_t n = api_->centerline(instance_, buffer_.data(), 4096);
    std::vector<Eigen::Vector3d> points(n);
    for (uint32_t i = 0; i < n; ++i) points[i] = Eigen::Vector3d(buffer_.data() + 3 * i);
    return points;
  }
  std::vector<double> articulatedTwist() override {
    if (api_->articulated_twist == nullptr) return {};
    buffer_.resize(4096);
    const uint32_t n = api_->articulated_twist(instance_, buffer_.data(), 4096);
    return {buffer_.begin(), buffer_.begin() + n};
  }

 private:
  std::string name() const { return library_.file().filename().string(); }
  void check(stylet_status status, const char* call) const {
    if (status != STYLET_OK) throw PlantError(name() + " " + call + ": " + api_->last_error(instance_));
  }
  SharedLibrary library_;
  const stylet_driver_api* api_;
  void* instance_;
  std::vector<double> buffer_;
};

bool looksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

std::filesystem::path executableDirectory() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::string_view pluginKindName(PluginKind kind) {
  return kind == PluginKind::controller ? "controller" : "driver";
}

std::string pluginFileName(PluginKind kind, const std::string& name) {
  return "libstylet_" + std::string(pluginKindName(kind)) + "_" + name + ".so";
}

std::vector<std::filesystem::path> pluginSearchDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("STYLET_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':')) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  for (const std::filesystem::path& dir :
       {executableDirectory(), std::filesystem::path(STYLET_BUILD_PLUGIN_DIR),
        std::filesystem::path(STYLET_INSTALL_PLUGIN_DIR)}) {
    if (!dir.empty()) dirs.push_back(dir);
  }
  return dirs;
}

std::filesystem::path locatePlugin(PluginKind kind, const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return name_or_path;
  const std::string file = pluginFileName(kind, name_or_path);
  std::string searched;
  for (const auto& dir : pluginSearchDirectories()) {
    if (std::filesystem::exists(dir / file)) return dir / file;
    searched += (searched.empty() ? "" : ", ") + dir.string();
  }
  throw PluginLoadError(file + ": not found in " + searched + " (set STYLET_PLUGIN_PATH)");
}

std::unique_ptr<TipController> loadControllerPlugin(const std::string& name_or_path,
                                                    const std::string& config_text) {
  return std::make_unique<ControllerPlugin>(locatePlugin(PluginKind::controller, name_or_path), config_text);
}

std::unique_ptr<PlantDriver> loadDriverPlugin(const std::string& name_or_path,
                                              const std::string& config_text) {
  return std::make_unique<DriverPlugin>(locatePlugin(PluginKind::driver, name_or_path), config_text);
}

std::vector<PluginListing> discoverPlugins() {
  std::vector<PluginListing> listings;
  std::set<std::string> seen;  // a file name found earlier in the search order shadows later ones
  for (const auto& dir : pluginSearchDirectories()) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind("libstylet_", 0) != 0 || entry.path().extension() != ".so" || !seen.insert(file).second)
        continue;
      PluginListing listing;
      listing.file = entry.path();
      listing.kind = file.rfind("libstylet_driver_", 0) == 0 ? PluginKind::driver : PluginKind::controller;
      try {
        SharedLibrary library(entry.path());
        if (listing.kind == PluginKind::controller) {
          const auto* api = controllerApi(library);
          listing.name = api->name;
          listing.description = api->description;
        } else {
          const auto* api = driverApi(library);
          listing.name = api->name;
          listing.description = api->description;
        }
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
