#pragma once
/// @file
/// Start-up and shut-down of a plant, written once for every host path (the run loop, open-loop comparison,
/// calibration insertions, the emulator's simulated plant). The host never resets hardware: only a plant
/// that declares it can reset itself is reset on the way up.

#include <functional>
#include <optional>
#include <string>

#include "simulation/plant_driver.hpp"

namespace stylet {

/// Receives each lifecycle transition as it happens ("configure: done", "release failed: ...").
using PlantEventSink = std::function<void(const std::string&)>;

/// configure, reset (only a plant that resets itself), activate; each transition an event. Returns the
/// device's own limits (read after configure), if it reports any. Throws what the plant throws.
std::optional<DeviceLimits> startPlant(PlantDriver& plant, const PlantEventSink& event = {});

/// release, deactivate, cleanup, each tried even when an earlier one failed: a plant that cannot reach its
/// safe state must be reported, never ignored. Returns the failures ("" when the safe state was reached).
/// Never throws.
std::string shutDownPlant(PlantDriver& plant, const PlantEventSink& event = {}) noexcept;

}  // namespace stylet
