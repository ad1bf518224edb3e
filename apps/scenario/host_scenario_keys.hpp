#pragma once
/// @file
/// The scenario keys the host reads itself (name, timing, mode, the plugins' names, reference, sensor,
/// safety, open-loop profile, calibration, outputs, paper figures). The plugins' own sections come from the
/// keys each plugin declares.

#include <vector>

#include "apps/scenario/scenario_schema.hpp"

namespace stylet {

std::vector<KeySpec> hostScenarioKeys();

}  // namespace stylet
