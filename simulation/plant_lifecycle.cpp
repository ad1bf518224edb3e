#include "simulation/plant_lifecycle.hpp"

namespace stylet {

std::optional<DeviceLimits> startPlant(PlantDriver& plant, const PlantEventSink& event) {
  const auto step = [&](const char* what, auto&& call) {
    call();
    if (event) event(std::string(what) + ": done");
  };
  step("configure", [&] { plant.configure(); });
  if (plant.capabilities().can_reset) step("reset", [&] { plant.reset(); });
  const std::optional<DeviceLimits> limits = plant.deviceLimits();
  step("activate", [&] { plant.activate(); });
  return limits;
}

std::string shutDownPlant(PlantDriver& plant, const PlantEventSink& event) noexcept {
  std::string problems;
  const auto attempt = [&](const char* what, auto&& call) {
    std::string failure;
    try {
      call();
    } catch (const std::exception& e) {
      failure = e.what();
    } catch (...) {
      failure = "unknown error";
    }
    try {
      if (failure.empty()) {
        if (event) event(std::string(what) + ": done");
      } else {
        problems += std::string(problems.empty() ? "" : "; ") + what + " failed: " + failure;
        if (event) event(std::string(what) + " failed: " + failure);
      }
    } catch (...) {
      // An event sink that cannot record (a full disk) must not keep the plant from its safe state.
    }
  };
  attempt("release", [&] { plant.release(); });
  attempt("deactivate", [&] { plant.deactivate(); });
  attempt("cleanup", [&] { plant.cleanup(); });
  return problems;
}

}  // namespace stylet
