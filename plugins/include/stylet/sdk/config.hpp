#pragma once
/// @file
/// stylet::sdk::Config: the resolved configuration a plugin's create() receives.

#include <stylet/plugin_api.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "stylet/sdk/error.hpp"
#include "stylet/sdk/sized_structs.hpp"

namespace stylet::sdk {

/// The resolved configuration create() receives. Every declared key with a default is present; the host
/// has checked types and ranges, so these readers fail only on a key the plugin did not declare.
class Config {
 public:
  explicit Config(const stylet_config* config) {
    if (config == nullptr) throw Error(STYLET_INVALID_CONFIG, "no configuration");
    config_ = readSized(*config);
  }
  bool has(const std::string& path) const { return find(path).has_value(); }
  double number(const std::string& path) const { return numbers(path, 1)[0]; }
  long long integer(const std::string& path) const { return static_cast<long long>(number(path)); }
  bool boolean(const std::string& path) const { return number(path) != 0.0; }
  std::array<double, 3> vector3(const std::string& path) const {
    const std::vector<double> v = numbers(path, 3);
    return {v[0], v[1], v[2]};
  }
  /// All numbers of a list key (a point list row after row); `expected` > 0 checks the count.
  std::vector<double> numbers(const std::string& path, std::size_t expected = 0) const {
    const stylet_config_value v = get(path);
    if (v.numbers == nullptr || (expected > 0 && v.count != expected))
      throw Error(STYLET_INVALID_CONFIG, path + ": expected " + std::to_string(expected) + " number(s)");
    return {v.numbers, v.numbers + v.count};
  }
  std::string text(const std::string& path) const {
    const stylet_config_value v = get(path);
    if (v.text == nullptr) throw Error(STYLET_INVALID_CONFIG, path + ": expected text");
    return v.text;
  }
  /// The same resolved section as YAML text, for plugins that prefer their own parser.
  std::string yaml() const { return config_.yaml ? config_.yaml : ""; }
  /// How often the host calls update() or advance() [s].
  double loopPeriodS() const { return config_.loop_period_s; }

 private:
  // The values are read with the host's stride (rule 5), only the members within it: a host of a newer
  // header may pass bigger entries, a 4.0/4.1 host passes no stride (entries of the 4.0 size).
  std::optional<stylet_config_value> find(const std::string& path) const {
    const std::size_t stride = config_.value_size != 0 ? config_.value_size : sizeof(stylet_config_value);
    const auto* bytes = reinterpret_cast<const unsigned char*>(config_.values);
    for (uint32_t i = 0; bytes != nullptr && i < config_.value_count; ++i) {
      stylet_config_value value{};
      std::memcpy(&value, bytes + i * stride, std::min(stride, sizeof(value)));
      if (value.path != nullptr && path == value.path) return value;
    }
    return std::nullopt;
  }
  stylet_config_value get(const std::string& path) const {
    const std::optional<stylet_config_value> v = find(path);
    if (!v) throw Error(STYLET_INVALID_CONFIG, path + ": missing");
    return *v;
  }
  stylet_config config_{};
};

}  // namespace stylet::sdk
