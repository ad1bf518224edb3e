#pragma once
/// @file
/// Reading the nodes of a strictly loaded YAML file (common/strict_yaml.hpp) with messages that name the
/// file, line, column and key: "cameras.yaml:4:12: cameras[0].fx_px: expected a finite number, got 'x'".
/// `Error` is the exception the file's reader throws (constructed from the message).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace stylet {

template <typename Error>
class YamlFileReader {
 public:
  YamlFileReader(std::string file, YAML::Node root) : file_(std::move(file)), root_(std::move(root)) {}

  const std::string& file() const { return file_; }
  const YAML::Node& root() const { return root_; }

  /// Throws Error "file:line:column: key: what" (the node's position, or the file's when it has none).
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& what) const {
    const YAML::Mark mark = node ? node.Mark() : root_.Mark();
    std::ostringstream text;
    text << file_;
    if (mark.line >= 0) text << ':' << mark.line + 1 << ':' << mark.column + 1;
    text << ": " << key << ": " << what;
    throw Error(text.str());
  }
  double number(const YAML::Node& map, const std::string& path, const std::string& key) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, path + key, "missing; expected a number");
    return numberAt(node, path + key);
  }
  double numberAt(const YAML::Node& node, const std::string& where) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
      fail(node, where,
           "expected a finite number, got '" + (node.IsScalar() ? node.Scalar() : "a collection") + "'");
    return value;
  }
  /// A whole number within [minimum, maximum].
  long long integer(const YAML::Node& map, const std::string& path, const std::string& key,
                    long long minimum = -1000000, long long maximum = 1000000) const {
    const double value = number(map, path, key);
    if (value != std::floor(value) || value < static_cast<double>(minimum) ||
        value > static_cast<double>(maximum))
      fail(map[key], path + key,
           "expected a whole number from " + std::to_string(minimum) + " to " + std::to_string(maximum));
    return static_cast<long long>(value);
  }
  std::vector<double> numbers(const YAML::Node& map, const std::string& path, const std::string& key,
                              std::size_t count) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, path + key, "missing; expected a list of " + std::to_string(count) + " numbers");
    if (!node.IsSequence() || node.size() != count)
      fail(node, path + key, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i)
      values.push_back(numberAt(node[i], path + key + "[" + std::to_string(i) + "]"));
    return values;
  }
  std::string text(const YAML::Node& map, const std::string& path, const std::string& key) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, path + key, "missing; expected a text");
    if (!node.IsScalar()) fail(node, path + key, "expected a text");
    return node.Scalar();
  }
  /// Refuses any key of `map` not in `known`, listing the known ones.
  void onlyKnownKeys(const YAML::Node& map, const std::string& path,
                     const std::set<std::string>& known) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "(complex key)";
      if (!known.count(key)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(entry.first, path + key, "unknown key; expected one of " + list);
      }
    }
  }

 private:
  std::string file_;
  YAML::Node root_;
};

}  // namespace stylet
