#pragma once
/// @file
/// A plugin's configuration as the host sees it: the keys the plugin declares (read from its key table) and
/// the resolved values the host hands to create().

#include <stylet/plugin_api.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stylet {

struct PluginKey {
  std::string path;  ///< below the plugin's section
  stylet_key_type type = STYLET_KEY_NUMBER;
  uint32_t flags = 0;  ///< STYLET_KEY_* bits
  std::string unit, default_yaml, doc;
  std::vector<std::string> choices;
  double minimum = 0.0, maximum = 0.0;
  uint32_t row_width = 3;
};

/// Reads a key table with the plugin's stride, only the members the stride covers. Throws
/// std::invalid_argument naming the entry when one is unusable (no path, unknown type, no choices).
std::vector<PluginKey> readKeyTable(const stylet_config_key* keys, uint32_t count, uint32_t stride);

struct PluginConfigValue {
  std::string path;
  stylet_key_type type = STYLET_KEY_NUMBER;
  std::vector<double> numbers;
  std::optional<std::string> text;
};

/// Resolved values for one plugin, and the stylet_config view create() receives.
class PluginConfiguration {
 public:
  std::vector<PluginConfigValue> values;
  std::string yaml;  ///< the same section as YAML text
  double loop_period_s = 0.0;

  /// Valid while this object lives and is not changed.
  const stylet_config* view() const;

 private:
  mutable std::vector<stylet_config_value> c_values_;
  mutable stylet_config c_config_{};
};

}  // namespace stylet
