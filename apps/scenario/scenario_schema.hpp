#pragma once
/// @file
/// What a scenario key may hold: its type, unit, default, range and meaning (KeySpec), and the set of keys
/// one scenario is checked against (ScenarioSchema): the host's own keys and those its plugins declare.

#include <limits>
#include <string>
#include <vector>

namespace stylet {

enum class ValueKind {
  number,  ///< finite real
  integer,
  text,
  boolean,
  choice,             ///< one of `choices`
  vector2,            ///< [a, b]
  vector3,            ///< [x, y, z]
  number_or_vector3,  ///< one number for all three, or three
  point_list,         ///< [[x, y, z], ...], or rows of row_width numbers
  number_list,        ///< [a, b, ...], at least one
  file,               ///< a path, relative to the scenario file's folder
};

struct KeySpec {
  std::string path;  ///< dotted, e.g. "controller.horizon"
  ValueKind kind = ValueKind::number;
  std::string unit;          ///< "mm", "s", "1/(mm N)", or "" for none
  std::string default_yaml;  ///< YAML text of the default; empty with required = false: none
  std::string doc;
  bool required = false;
  double minimum = -std::numeric_limits<double>::infinity();  ///< for numbers and list entries
  double maximum = std::numeric_limits<double>::infinity();
  bool minimum_exclusive = false;
  bool maximum_exclusive = false;
  bool allow_infinity = false;
  std::vector<std::string> choices;
  int row_width = 3;  ///< numbers per row of a point_list
  std::string row_meaning = "[x, y, z] points";
  /// The key applies only when the key `only_when_key` has one of `only_when_values`.
  std::string only_when_key;
  std::vector<std::string> only_when_values;
};

class ScenarioSchema final {
 public:
  explicit ScenarioSchema(std::vector<KeySpec> keys);
  const std::vector<KeySpec>& keys() const { return keys_; }
  const KeySpec* find(const std::string& path) const;
  /// True when some key lies below `path` (it is a section).
  bool isSection(const std::string& path) const;
  /// Keys directly below a section, for "expected one of" messages.
  std::vector<std::string> sectionKeys(const std::string& section) const;

 private:
  std::vector<KeySpec> keys_;
};

/// Human text for what a key expects, e.g. "a number > 0 (s)".
std::string describeExpected(const KeySpec& spec);
/// A key reference as a Markdown table.
std::string schemaMarkdown(const std::vector<KeySpec>& keys);

}  // namespace stylet
