#pragma once
/// @file
/// Dotted key paths in a YAML tree: reading one and writing one (creating the sections on the way).

#include <yaml-cpp/yaml.h>

#include <string>

namespace stylet {

/// The node at "a.b.c", or an undefined node when any part is missing.
YAML::Node lookup(const YAML::Node& root, const std::string& path);
/// Sets "a.b.c" to value, turning missing or non-mapping parents into sections.
void assign(YAML::Node root, const std::string& path, const YAML::Node& value);

}  // namespace stylet
