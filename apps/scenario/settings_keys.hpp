#pragma once
/// @file
/// A host settings struct declares its scenario keys once, beside its members:
///
///     struct SafetyLimits {
///       double max_tension_N = 7.0;
///       template <typename Keys> static void declareKeys(Keys& k) {
///         k.number("max_tension_N", &SafetyLimits::max_tension_N, "N", "Host clamp ...").above(0);
///       }
///     };
///
/// SettingsKeys<Settings> runs that declaration into the SDK's key table (the one plugins declare theirs
/// with), takes each key's default from the member's initialiser (Settings{}), and fills a Settings from the
/// scenario's resolved section with the SDK's configuration reader, so the loader has no code per key. A
/// member may also be reached by a callable (nested structs: `[](auto& s) -> auto& { return s.plane.normal;
/// }`).

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario_schema.hpp"
#include "apps/scenario/yaml_tree.hpp"
#include "stylet/sdk/config.hpp"
#include "stylet/sdk/key_table.hpp"

namespace stylet {

/// What a host key has beyond the SDK's key table: when it applies, and a default the loader derives.
struct HostKeyExtras {
  std::string only_when_key;
  std::vector<std::string> only_when_values;
  bool derived_default = false;  ///< no default in the table: the loader derives it (documented in doc)
  std::string row_meaning;       ///< point lists: what a row is, for messages
};

/// The setters of one host key: the SDK's ranges and flags, and when it applies.
class HostKeyBuilder {
 public:
  HostKeyBuilder(sdk::KeyBuilder key, std::vector<HostKeyExtras>& extras, std::size_t index)
      : key_(key), extras_(&extras), index_(index) {}
  HostKeyBuilder& atLeast(double minimum) {
    key_.atLeast(minimum);
    return *this;
  }
  HostKeyBuilder& above(double minimum) {
    key_.above(minimum);
    return *this;
  }
  HostKeyBuilder& atMost(double maximum) {
    key_.atMost(maximum);
    return *this;
  }
  HostKeyBuilder& below(double maximum) {
    key_.below(maximum);
    return *this;
  }
  HostKeyBuilder& within(double minimum, double maximum) {
    key_.atLeast(minimum).atMost(maximum);
    return *this;
  }
  HostKeyBuilder& required() {
    key_.required();
    return *this;
  }
  /// The key applies only when `selector` (a full path) has one of `values`.
  HostKeyBuilder& when(std::string selector, std::vector<std::string> values) {
    (*extras_)[index_].only_when_key = std::move(selector);
    (*extras_)[index_].only_when_values = std::move(values);
    return *this;
  }
  /// The table gives no default: the loader derives one (say how in the doc).
  HostKeyBuilder& derivedDefault() {
    (*extras_)[index_].derived_default = true;
    return *this;
  }
  HostKeyBuilder& rowMeaning(std::string meaning) {
    (*extras_)[index_].row_meaning = std::move(meaning);
    return *this;
  }

 private:
  sdk::KeyBuilder key_;
  std::vector<HostKeyExtras>* extras_;
  std::size_t index_;
};

template <typename Settings>
class SettingsKeys final {
  template <typename Access>
  using Member = std::remove_cvref_t<std::invoke_result_t<Access, Settings&>>;

 public:
  /// `section`: where the keys live in a scenario ("safety"; "" for the top level). A key that names no
  /// condition of its own applies only when `when_key` has one of `when_values` (none: always).
  explicit SettingsKeys(std::string section, std::string when_key = "",
                        std::vector<std::string> when_values = {})
      : section_(std::move(section)), when_key_(std::move(when_key)), when_values_(std::move(when_values)) {
    // A settings struct used for several sections (one per organ) is told which one it declares.
    if constexpr (requires { Settings::declareKeys(*this, section_); })
      Settings::declareKeys(*this, section_);
    else
      Settings::declareKeys(*this);
    keys_ = readKeyTable(table_.data(), table_.size(), sizeof(stylet_config_key));
  }

  /// The keys as scenario keys (full paths).
  std::vector<KeySpec> specs() const {
    std::vector<KeySpec> specs;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      KeySpec spec = keySpecsOf({keys_[i]}, "").front();
      spec.path = fullPath(keys_[i].path);
      const HostKeyExtras& extras = extras_[i];
      const bool own_condition = !extras.only_when_key.empty();
      spec.only_when_key = own_condition ? extras.only_when_key : when_key_;
      spec.only_when_values = own_condition ? extras.only_when_values : when_values_;
      if (extras.derived_default) spec.default_yaml.clear();
      if (!extras.row_meaning.empty()) spec.row_meaning = extras.row_meaning;
      specs.push_back(std::move(spec));
    }
    return specs;
  }

  /// A Settings filled from the resolved scenario: every key present there, the member's default otherwise.
  Settings read(const YAML::Node& resolved_root) const {
    Settings settings;
    readInto(resolved_root, settings);
    return settings;
  }
  void readInto(const YAML::Node& resolved_root, Settings& settings) const {
    const YAML::Node section = section_.empty() ? resolved_root : lookup(resolved_root, section_);
    const PluginConfiguration values = configurationOf(section, keys_, 0.0, false);
    const sdk::Config config(values.view());
    for (const Binding& binding : bindings_)
      if (config.has(binding.path)) binding.read(config, settings);
  }

  /// Keys whose table default does not read back as the member's initialiser (should be none).
  std::vector<std::string> defaultsThatDiffer() const {
    const std::vector<KeySpec> all = specs();
    std::vector<std::string> differ;
    for (std::size_t i = 0; i < bindings_.size(); ++i) {
      if (all[i].default_yaml.empty()) continue;
      // The default alone in a scenario, read back into settings that start from other values.
      YAML::Node root(YAML::NodeType::Map);
      std::vector<std::string> parts;
      for (std::size_t start = 0, dot = 0; dot != std::string::npos; start = dot + 1) {
        dot = all[i].path.find('.', start);
        parts.push_back(
            all[i].path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      }
      YAML::Node leaf = YAML::Load(all[i].default_yaml);
      for (auto part = parts.rbegin(); part != parts.rend(); ++part) {
        YAML::Node parent(YAML::NodeType::Map);
        parent[*part] = leaf;
        leaf = parent;
      }
      root = leaf;
      try {
        if (!bindings_[i].same(read(root), defaults_)) differ.push_back(all[i].path);
      } catch (const std::exception&) {
        differ.push_back(all[i].path);
      }
    }
    return differ;
  }

  // ---- The declaration interface a settings struct's declareKeys uses ----

  template <typename Access>
  HostKeyBuilder number(const std::string& name, Access access, const std::string& unit,
                        const std::string& doc) {
    using T = Member<Access>;
    if constexpr (std::is_same_v<T, std::optional<double>>) {
      return add(table_.number(name, unit, "", doc), name, access,
                 [](const sdk::Config& c, const std::string& p, T& m) { m = c.number(p); });
    } else {
      static_assert(std::is_same_v<T, double>, "number keys bind a double or a std::optional<double>");
      const double initial = std::invoke(access, defaults_);
      sdk::KeyBuilder key = table_.number(name, unit, sdk::yamlNumber(initial), doc);
      if (std::isinf(initial)) key.allowInfinity();
      return add(key, name, access,
                 [](const sdk::Config& c, const std::string& p, T& m) { m = c.number(p); });
    }
  }
  /// An integer member holding the value in its own unit times `scale` (mN for a key in N: scale 1000).
  template <typename Access>
  HostKeyBuilder integer(const std::string& name, Access access, const std::string& unit,
                         const std::string& doc, double scale = 1.0) {
    using T = Member<Access>;
    static_assert(std::is_integral_v<T>, "integer keys bind an integral member");
    const double initial = static_cast<double>(std::invoke(access, defaults_)) / scale;
    const sdk::KeyBuilder key = scale == 1.0 ? table_.integer(name, unit, sdk::yamlNumber(initial), doc)
                                             : table_.number(name, unit, sdk::yamlNumber(initial), doc);
    return add(key, name, access, [scale](const sdk::Config& c, const std::string& p, T& m) {
      m = static_cast<T>(std::llround(c.number(p) * scale));
    });
  }
  template <typename Access>
  HostKeyBuilder boolean(const std::string& name, Access access, const std::string& doc) {
    const bool initial = std::invoke(access, defaults_);
    return add(table_.boolean(name, initial ? "true" : "false", doc), name, access,
               [](const sdk::Config& c, const std::string& p, bool& m) { m = c.boolean(p); });
  }
  template <typename Access>
  HostKeyBuilder text(const std::string& name, Access access, const std::string& doc) {
    return add(table_.text(name, quoted(std::invoke(access, defaults_)), doc), name, access, readText);
  }
  template <typename Access>
  HostKeyBuilder file(const std::string& name, Access access, const std::string& doc) {
    return add(table_.file(name, quoted(std::invoke(access, defaults_)), doc), name, access, readText);
  }
  template <typename Access>
  HostKeyBuilder choice(const std::string& name, Access access, const std::vector<std::string>& choices,
                        const std::string& doc) {
    return add(table_.choice(name, choices, std::invoke(access, defaults_), doc), name, access, readText);
  }
  /// A choice held as an enum: `names` pairs each choice with its value.
  template <typename Access, typename Enum = Member<Access>>
  HostKeyBuilder enumChoice(const std::string& name, Access access,
                            const std::vector<std::pair<std::string, Enum>>& names, const std::string& doc) {
    std::vector<std::string> choices;
    std::string initial;
    for (const auto& [text, value] : names) {
      choices.push_back(text);
      if (value == std::invoke(access, defaults_)) initial = text;
    }
    return add(table_.choice(name, choices, initial, doc), name, access,
               [names](const sdk::Config& c, const std::string& p, Enum& m) {
                 const std::string given = c.text(p);
                 for (const auto& [text, value] : names)
                   if (text == given) m = value;
               });
  }
  template <typename Access>
  HostKeyBuilder vector3(const std::string& name, Access access, const std::string& unit,
                         const std::string& doc) {
    using T = Member<Access>;
    const T initial = std::invoke(access, defaults_);
    return add(table_.vector3(name, unit, sdk::yamlList({initial[0], initial[1], initial[2]}), doc), name,
               access, [](const sdk::Config& c, const std::string& p, T& m) {
                 const std::array<double, 3> v = c.vector3(p);
                 for (int i = 0; i < 3; ++i) m[i] = v[i];
               });
  }
  template <typename Access>
  HostKeyBuilder vector2(const std::string& name, Access access, const std::string& unit,
                         const std::string& doc) {
    const Eigen::Vector2d initial = std::invoke(access, defaults_);
    return add(table_.vector2(name, unit, sdk::yamlList({initial.x(), initial.y()}), doc), name, access,
               [](const sdk::Config& c, const std::string& p, Eigen::Vector2d& m) {
                 const std::vector<double> v = c.numbers(p, 2);
                 m = {v[0], v[1]};
               });
  }
  template <typename Access>
  HostKeyBuilder numberList(const std::string& name, Access access, const std::string& unit,
                            const std::string& doc) {
    const std::vector<double>& initial = std::invoke(access, defaults_);
    std::string yaml;
    for (double v : initial) yaml += (yaml.empty() ? "[" : ", ") + sdk::yamlNumber(v);
    return add(table_.numberList(name, unit, yaml.empty() ? "" : yaml + "]", doc), name, access,
               [](const sdk::Config& c, const std::string& p, std::vector<double>& m) { m = c.numbers(p); });
  }
  /// Rows of row_width numbers, without a default, into a member of any type through `convert`.
  template <typename Access, typename Convert>
  HostKeyBuilder rows(const std::string& name, Access access, std::uint32_t row_width,
                      const std::string& unit, const std::string& doc, Convert convert) {
    using T = Member<Access>;
    return add<false>(table_.pointList(name, row_width, unit, "", doc), name, access,
                      [convert, row_width](const sdk::Config& c, const std::string& p, T& m) {
                        const std::vector<double> flat = c.numbers(p);
                        m = T{};
                        for (std::size_t i = 0; i + row_width <= flat.size(); i += row_width)
                          convert(&flat[i], m);
                      });
  }

 private:
  struct Binding {
    std::string path;  ///< below the section
    std::function<void(const sdk::Config&, Settings&)> read;
    std::function<bool(const Settings&, const Settings&)> same;
  };

  static std::string quoted(const std::string& text) {
    if (text.empty()) return "";
    YAML::Emitter out;
    out << text;  // quoted only where YAML would read it as something else
    return out.c_str();
  }
  static void readText(const sdk::Config& c, const std::string& p, std::string& m) { m = c.text(p); }

  std::string fullPath(const std::string& path) const {
    return section_.empty() ? path : section_ + "." + path;
  }

  /// kCompare false: a member without ==, of a key without a default (rows).
  template <bool kCompare = true, typename Access, typename Read>
  HostKeyBuilder add(sdk::KeyBuilder key, const std::string& name, Access access, Read reader) {
    bindings_.push_back({name,
                         [access, reader, name](const sdk::Config& c, Settings& s) {
                           reader(c, name, std::invoke(access, s));
                         },
                         [access](const Settings& a, const Settings& b) {
                           if constexpr (kCompare) {
                             return static_cast<bool>(std::invoke(access, a) == std::invoke(access, b));
                           } else {
                             (void)access, (void)a, (void)b;
                             return true;
                           }
                         }});
    extras_.push_back({});
    return HostKeyBuilder(key, extras_, extras_.size() - 1);
  }

  std::string section_, when_key_;
  std::vector<std::string> when_values_;
  const Settings defaults_{};  ///< the members' initialisers: every key's default
  sdk::KeyTable table_;
  std::vector<HostKeyExtras> extras_;
  std::vector<Binding> bindings_;
  std::vector<PluginKey> keys_;  ///< the table as the host reads plugins' tables
};

}  // namespace stylet
