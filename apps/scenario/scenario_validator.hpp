#pragma once
/// @file
/// Checks a scenario tree against a schema and collects every problem as
/// "file:line:column: key.path: what was expected" (or "file: --set key.path: ..." for an override).

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "apps/scenario/scenario_schema.hpp"

namespace stylet {

class ScenarioValidator final {
 public:
  ScenarioValidator(std::string file, std::set<std::string> overridden);

  std::vector<std::string> problems;

  void fail(const YAML::Node& node, const std::string& path, const std::string& message);
  /// Unknown keys, wrong types and out-of-range values in the tree below `section`. A note per section
  /// (e.g. "keys of plant.driver geometric") is added to unknown-key messages.
  void walk(const YAML::Node& map, const std::string& section, const ScenarioSchema& schema,
            const std::map<std::string, std::string>& section_notes = {});
  bool checkValue(const YAML::Node& node, const KeySpec& spec) const;
  /// Makes a file path relative to the scenario's folder absolute, and checks it exists.
  void resolveFile(YAML::Node node, const std::string& path);
  static std::string shown(const YAML::Node& node);

 private:
  bool number(const YAML::Node& node, const KeySpec& spec, double& value) const;
  bool numberList(const YAML::Node& node, const KeySpec& spec, std::size_t size) const;

  std::string file_;
  std::filesystem::path folder_;
  std::set<std::string> overridden_;
};

}  // namespace stylet
