#pragma once
/// @file
/// `stylet plugins`: the plugin search path, every plugin found with its capabilities and keys, and why any
/// were refused.

namespace stylet {

/// Returns the exit code (0).
int runPluginsCommand();

}  // namespace stylet
