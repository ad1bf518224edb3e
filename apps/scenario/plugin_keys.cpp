#include "apps/scenario/plugin_keys.hpp"

#include <algorithm>
#include <stylet/plugin_sdk.hpp>

#include "apps/scenario/host_scenario_keys.hpp"
#include "plugins/plugin_config.hpp"
#include "plugins/plugin_loader.hpp"

namespace stylet {
namespace {

ValueKind kindOf(stylet_key_type type) {
  switch (type) {
    case STYLET_KEY_NUMBER:
      return ValueKind::number;
    case STYLET_KEY_INTEGER:
      return ValueKind::integer;
    case STYLET_KEY_TEXT:
      return ValueKind::text;
    case STYLET_KEY_BOOLEAN:
      return ValueKind::boolean;
    case STYLET_KEY_CHOICE:
      return ValueKind::choice;
    case STYLET_KEY_VECTOR2:
      return ValueKind::vector2;
    case STYLET_KEY_VECTOR3:
      return ValueKind::vector3;
    case STYLET_KEY_NUMBER_OR_VECTOR3:
      return ValueKind::number_or_vector3;
    case STYLET_KEY_NUMBER_LIST:
      return ValueKind::number_list;
    case STYLET_KEY_POINT_LIST:
      return ValueKind::point_list;
    case STYLET_KEY_FILE:
      return ValueKind::file;
  }
  return ValueKind::text;
}

std::vector<double> numbersOf(const YAML::Node& node, stylet_key_type type) {
  std::vector<double> numbers;
  if (node.IsScalar()) {
    const double v = type == STYLET_KEY_BOOLEAN ? (node.as<bool>() ? 1.0 : 0.0) : node.as<double>();
    numbers.assign(type == STYLET_KEY_NUMBER_OR_VECTOR3 ? 3 : 1, v);
    return numbers;
  }
  for (const auto& item : node) {
    if (item.IsSequence()) {
      for (const auto& x : item) numbers.push_back(x.as<double>());
    } else {
      numbers.push_back(item.as<double>());
    }
  }
  return numbers;
}

// The node at a dotted path below `section`, found through const lookups (which never insert, so the tree
// needs no copy); an undefined node when absent. Only copies are made: assigning yaml-cpp nodes would rebind
// the tree's own.
YAML::Node nodeAt(const YAML::Node& section, const std::string& path, std::size_t start = 0) {
  if (!section || !section.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const std::size_t dot = path.find('.', start);
  const YAML::Node child =
      section[path.substr(start, dot == std::string::npos ? std::string::npos : dot - start)];
  return dot == std::string::npos ? child : nodeAt(child, path, dot + 1);
}

}  // namespace

std::vector<KeySpec> keySpecsOf(const std::vector<PluginKey>& keys, const std::string& section,
                                const std::string& only_when_key,
                                const std::vector<std::string>& only_when_values) {
  std::vector<KeySpec> specs;
  for (const PluginKey& k : keys) {
    KeySpec s;
    s.path = section + "." + k.path;
    s.kind = kindOf(k.type);
    s.unit = k.unit;
    s.default_yaml = (k.flags & STYLET_KEY_REQUIRED) ? "" : k.default_yaml;
    s.doc = k.doc;
    s.required = (k.flags & STYLET_KEY_REQUIRED) != 0;
    s.minimum = k.minimum;
    s.maximum = k.maximum;
    s.minimum_exclusive = (k.flags & STYLET_KEY_MINIMUM_EXCLUSIVE) != 0;
    s.maximum_exclusive = (k.flags & STYLET_KEY_MAXIMUM_EXCLUSIVE) != 0;
    s.allow_infinity = (k.flags & STYLET_KEY_ALLOW_INFINITY) != 0;
    s.choices = k.choices;
    s.row_width = static_cast<int>(k.row_width);
    if (s.kind == ValueKind::point_list)
      s.row_meaning = "rows of " + std::to_string(k.row_width) + " numbers";
    s.only_when_key = only_when_key;
    s.only_when_values = only_when_values;
    specs.push_back(std::move(s));
  }
  return specs;
}

PluginConfiguration configurationOf(const YAML::Node& resolved_section, const std::vector<PluginKey>& keys,
                                    double loop_period_s, bool with_yaml_text) {
  PluginConfiguration config;
  config.loop_period_s = loop_period_s;
  for (const PluginKey& k : keys) {
    const YAML::Node leaf = nodeAt(resolved_section, k.path);
    if (!leaf || !leaf.IsDefined() || leaf.IsNull()) continue;
    PluginConfigValue value;
    value.path = k.path;
    value.type = k.type;
    if (k.type == STYLET_KEY_TEXT || k.type == STYLET_KEY_CHOICE || k.type == STYLET_KEY_FILE) {
      value.text = leaf.Scalar();
    } else {
      value.numbers = numbersOf(leaf, k.type);
    }
    config.values.push_back(std::move(value));
  }
  if (resolved_section && with_yaml_text) {
    YAML::Emitter out;
    out << resolved_section;
    config.yaml = out.c_str();
  }
  return config;
}

const std::vector<PluginKey>& compareMappingKeys() {
  static const std::vector<PluginKey> keys = [] {
    sdk::KeyTable table;
    declareMappingKeys(table, "", "geometric model in `stylet compare`");
    return readKeyTable(table.data(), table.size(), sizeof(stylet_config_key));
  }();
  return keys;
}

std::vector<KeySpec> documentedScenarioKeys() {
  std::vector<KeySpec> keys = hostScenarioKeys();
  std::vector<PluginListing> plugins = discoverPlugins();
  std::stable_sort(plugins.begin(), plugins.end(), [](const PluginListing& a, const PluginListing& b) {
    return a.info.kind != b.info.kind ? a.info.kind == PluginKind::driver : a.info.name < b.info.name;
  });
  for (const PluginListing& p : plugins) {
    if (!p.usable) continue;
    const bool driver = p.info.kind == PluginKind::driver;
    const std::vector<KeySpec> specs =
        keySpecsOf(p.info.keys, driver ? "plant" : "controller",
                   driver ? "plant.driver" : "controller.plugin", {p.info.name});
    keys.insert(keys.end(), specs.begin(), specs.end());
  }
  return keys;
}

}  // namespace stylet
