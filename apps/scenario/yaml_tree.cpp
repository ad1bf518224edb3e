#include "apps/scenario/yaml_tree.hpp"

#include <sstream>
#include <vector>

namespace stylet {

YAML::Node lookup(const YAML::Node& root, const std::string& path) {
  std::stringstream parts(path);
  std::string part;
  std::vector<YAML::Node> chain{root};
  while (std::getline(parts, part, '.')) {
    const YAML::Node& parent = chain.back();
    if (!parent.IsMap() || !parent[part]) return YAML::Node(YAML::NodeType::Undefined);
    chain.push_back(parent[part]);
  }
  return chain.back();
}

void assign(YAML::Node root, const std::string& path, const YAML::Node& value) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node parent = chain.back();
    if (!parent[parts[i]] || !parent[parts[i]].IsMap()) parent[parts[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(parent[parts[i]]);
  }
  chain.back()[parts.back()] = value;
}

}  // namespace stylet
