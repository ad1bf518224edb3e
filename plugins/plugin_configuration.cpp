#include "plugins/plugin_configuration.hpp"

#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace stylet {
namespace {

std::string text(const char* s) { return s ? s : ""; }

std::vector<std::string> splitChoices(const std::string& joined) {
  std::vector<std::string> choices;
  std::size_t start = 0;
  while (start <= joined.size() && !joined.empty()) {
    const std::size_t bar = joined.find('|', start);
    choices.push_back(joined.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return choices;
}

}  // namespace

std::vector<PluginKey> readKeyTable(const stylet_config_key* keys, uint32_t count, uint32_t stride) {
  std::vector<PluginKey> out;
  if (count == 0) return out;
  if (keys == nullptr)
    throw std::invalid_argument("declares " + std::to_string(count) + " keys but no table");
  if (stride < offsetof(stylet_config_key, row_width))
    throw std::invalid_argument("key table stride " + std::to_string(stride) + " is below the 4.0 minimum");
  const auto* bytes = reinterpret_cast<const unsigned char*>(keys);
  for (uint32_t i = 0; i < count; ++i) {
    stylet_config_key key{};
    std::memcpy(&key, bytes + static_cast<std::size_t>(i) * stride,
                std::min<std::size_t>(stride, sizeof(key)));
    PluginKey k;
    k.path = text(key.path);
    const std::string where = "key " + std::to_string(i) + (k.path.empty() ? "" : " (" + k.path + ")");
    if (k.path.empty() || k.path.front() == '.' || k.path.back() == '.')
      throw std::invalid_argument(where + ": no usable path");
    if (key.type < STYLET_KEY_NUMBER || key.type > STYLET_KEY_FILE)
      throw std::invalid_argument(where + ": unknown type " + std::to_string(key.type));
    k.type = static_cast<stylet_key_type>(key.type);
    k.flags = key.flags;
    k.unit = text(key.unit);
    k.default_yaml = text(key.default_yaml);
    k.doc = text(key.doc);
    k.minimum = key.minimum;
    k.maximum = key.maximum;
    if (k.type == STYLET_KEY_CHOICE) {
      k.choices = splitChoices(text(key.choices));
      if (k.choices.empty()) throw std::invalid_argument(where + ": a choice without choices");
    }
    if (stride >= offsetof(stylet_config_key, row_width) + sizeof(key.row_width) && key.row_width > 0)
      k.row_width = key.row_width;
    out.push_back(std::move(k));
  }
  return out;
}

const stylet_config* PluginConfiguration::view() const {
  c_values_.clear();
  for (const PluginConfigValue& v : values) {
    stylet_config_value c{};
    c.path = v.path.c_str();
    c.type = static_cast<uint32_t>(v.type);
    c.count = static_cast<uint32_t>(v.numbers.size());
    c.numbers = v.text ? nullptr : v.numbers.data();
    c.text = v.text ? v.text->c_str() : nullptr;
    c_values_.push_back(c);
  }
  c_config_ = stylet_config{};
  c_config_.struct_size = sizeof(stylet_config);
  c_config_.value_count = static_cast<uint32_t>(c_values_.size());
  c_config_.values = c_values_.data();
  c_config_.yaml = yaml.c_str();
  c_config_.loop_period_s = loop_period_s;
  c_config_.value_size = sizeof(stylet_config_value);
  return &c_config_;
}

}  // namespace stylet
