#pragma once
/// @file
/// Reading a YAML file strictly: one document only, no key given twice in a mapping (yaml-cpp would keep the
/// first silently), and only regular files (a FIFO would block). Used for scenarios and calibration files.

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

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

}  // namespace stylet
