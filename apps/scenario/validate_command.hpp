#pragma once
/// @file
/// `stylet validate`: checks scenarios and their plugins' configuration without running anything.

#include <string>
#include <vector>

namespace stylet {

/// Returns the exit code (0 all valid, 2 a problem, each printed).
int runValidateCommand(const std::vector<std::string>& scenario_files,
                       const std::vector<std::string>& overrides);

}  // namespace stylet
