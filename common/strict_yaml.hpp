#pragma once
/// @file
/// Reading a YAML file strictly: one document only, no key given twice in a mapping (yaml-cpp would keep the
/// first silently), only regular files (a FIFO would block), and a bounded tree: nested aliases that would
/// expand to more than kMaxExpandedYamlNodes nodes are refused before anything walks them. Used for
/// scenarios, command-line overrides, sweep values, calibration and camera files.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

/// The most nodes a document may hold with its aliases expanded; the largest shipped scenario has ~300.
constexpr std::uint64_t kMaxExpandedYamlNodes = 100000;
/// The largest configuration file read (a scenario with a long inline waypoint list is ~100 kB).
constexpr std::uintmax_t kMaxYamlFileBytes = 16u << 20;

/// Every problem found, one per line, each "file:line:column: what".
class StrictYamlError : public std::runtime_error {
 public:
  explicit StrictYamlError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Loads the single document of `file`. Throws StrictYamlError (cannot open, not a regular file, not valid
/// YAML, a second document, duplicate keys at any depth).
YAML::Node loadStrictYamlFile(const std::string& file);

/// The same for a text given elsewhere (a --set value); `where` names it in the messages.
YAML::Node loadStrictYamlText(const std::string& text, const std::string& where);

}  // namespace stylet
