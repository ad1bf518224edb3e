#pragma once
/// @file
/// Declaring a plugin's configuration keys: KeyTable (the table the ABI passes, with storage for its
/// strings) and KeyBuilder (the setters of one key), and YAML text for defaults taken from C++ structs.

#include <stylet/plugin_api.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace stylet::sdk {

/// One key being declared; setters chain: keys.number("gain", "1/s", "2", "Steering gain.").above(0).
/// It names its key by position in its table, so it stays valid while the table grows (a later add() may
/// move the keys) for as long as the table itself lives.
class KeyBuilder {
 public:
  KeyBuilder(std::vector<stylet_config_key>& keys, std::size_t index) : keys_(&keys), index_(index) {}
  KeyBuilder& atLeast(double minimum) {
    key().minimum = minimum;
    key().flags &= ~static_cast<uint32_t>(STYLET_KEY_MINIMUM_EXCLUSIVE);
    return *this;
  }
  KeyBuilder& above(double minimum) {
    key().minimum = minimum;
    key().flags |= STYLET_KEY_MINIMUM_EXCLUSIVE;
    return *this;
  }
  KeyBuilder& atMost(double maximum) {
    key().maximum = maximum;
    key().flags &= ~static_cast<uint32_t>(STYLET_KEY_MAXIMUM_EXCLUSIVE);
    return *this;
  }
  KeyBuilder& below(double maximum) {
    key().maximum = maximum;
    key().flags |= STYLET_KEY_MAXIMUM_EXCLUSIVE;
    return *this;
  }
  KeyBuilder& required() {
    key().flags |= STYLET_KEY_REQUIRED;
    return *this;
  }
  KeyBuilder& allowInfinity() {
    key().flags |= STYLET_KEY_ALLOW_INFINITY;
    return *this;
  }

 private:
  stylet_config_key& key() { return (*keys_)[index_]; }
  std::vector<stylet_config_key>* keys_;
  std::size_t index_;
};

/// The keys a plugin declares, with storage for their strings. Build it once (a function-local static).
/// A copy holds copies of the strings (its keys point into its own storage); a move keeps them in place.
class KeyTable {
 public:
  KeyTable() = default;
  KeyTable(const KeyTable& other) { copyFrom(other); }
  KeyTable& operator=(const KeyTable& other) {
    if (this != &other) {
      strings_.clear();
      keys_.clear();
      copyFrom(other);
    }
    return *this;
  }
  // A deque's move hands over its blocks: every string, and so every pointer into one, stays where it was.
  KeyTable(KeyTable&&) noexcept = default;
  KeyTable& operator=(KeyTable&&) noexcept = default;
  ~KeyTable() = default;

  KeyBuilder number(const std::string& path, const std::string& unit, const std::string& default_yaml,
                    const std::string& doc) {
    return add(STYLET_KEY_NUMBER, path, unit, default_yaml, doc);
  }
  KeyBuilder integer(const std::string& path, const std::string& default_yaml, const std::string& doc) {
    return add(STYLET_KEY_INTEGER, path, "", default_yaml, doc);
  }
  /// An integer counted in a unit ("ms", "px").
  KeyBuilder integer(const std::string& path, const std::string& unit, const std::string& default_yaml,
                     const std::string& doc) {
    return add(STYLET_KEY_INTEGER, path, unit, default_yaml, doc);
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
  KeyBuilder vector2(const std::string& path, const std::string& unit, const std::string& default_yaml,
                     const std::string& doc) {
    return add(STYLET_KEY_VECTOR2, path, unit, default_yaml, doc);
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
    return KeyBuilder(keys_, keys_.size() - 1);
  }
  const char* keep(const std::string& s) { return strings_.emplace_back(s).c_str(); }
  const char* keep(const char* s) { return s == nullptr ? nullptr : keep(std::string(s)); }
  void copyFrom(const KeyTable& other) {
    for (stylet_config_key key : other.keys_) {
      key.path = keep(key.path);
      key.unit = keep(key.unit);
      key.default_yaml = keep(key.default_yaml);
      key.doc = keep(key.doc);
      key.choices = keep(key.choices);
      keys_.push_back(key);
    }
  }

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

}  // namespace stylet::sdk
