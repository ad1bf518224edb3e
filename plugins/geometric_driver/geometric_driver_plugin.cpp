// The geometric model of the paper as a driver plugin.

#include "plugins/driver_adapter.hpp"
#include "simulation/geometric_plant.hpp"

namespace stylet {
namespace {

std::unique_ptr<PlantDriver> makeGeometricPlant(const YAML::Node& config) {
  const std::string p = "plant";
  GeometricPlantSettings settings;
  const auto discretization = parseDiscretization(readString(config, "discretization", p));
  if (!discretization) throw ConfigError(p + ".discretization: expected euler, euler_normalized or exact");
  settings.discretization = *discretization;
  const auto input = parsePlantInput(readString(config, "input", p));
  if (!input) throw ConfigError(p + ".input: expected virtual or tensions");
  settings.input = *input;
  settings.initial_state = makeTipState(readVector3(config, "initial_position_mm", p),
                                        readVector3(config, "initial_direction", p));
  settings.substeps = readInteger(config, "substeps", p);
  settings.mapping = readTensionMapping(config["mapping"], p + ".mapping");
  return std::make_unique<GeometricPlant>(settings);
}

stylet_driver_api makeApi() {
  stylet_driver_api api{};
  fillDriverApi(api, "geometric", "The paper's geometric bilinear model (eqs. 1-7) as a plant",
                &makeGeometricPlant);
  return api;
}

const stylet_driver_api kApi = makeApi();

}  // namespace
}  // namespace stylet

extern "C" STYLET_EXPORT const stylet_driver_api* stylet_driver_entry(void) { return &stylet::kApi; }
