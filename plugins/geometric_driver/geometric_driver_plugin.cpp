// The geometric model of the paper as a driver plugin.

#include "plugins/plant_driver_plugin.hpp"
#include "plugins/plugin_config.hpp"
#include "simulation/geometric_plant.hpp"

namespace stylet {
namespace {

std::unique_ptr<PlantDriver> makeGeometricPlant(const sdk::Config& config) {
  GeometricPlantSettings settings;
  if (toVector3(config.vector3("initial_direction")).norm() < 1e-9)
    throw ConfigError("initial_direction: must not be the zero vector");
  settings.discretization = *parseDiscretization(config.text("discretization"));
  settings.input = *parsePlantInput(config.text("input"));
  settings.initial_state = makeTipState(toVector3(config.vector3("initial_position_mm")),
                                        toVector3(config.vector3("initial_direction")));
  settings.substeps = static_cast<int>(config.integer("substeps"));
  settings.tube_radius_mm = config.number("tube_radius_mm");
  settings.mapping = readTensionMapping(config, "mapping.", "plant.mapping");
  try {
    return std::make_unique<GeometricPlant>(settings);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("plant: ") + e.what());
  }
}

class GeometricDriver final : public PlantDriverPlugin {
 public:
  explicit GeometricDriver(const sdk::Config& config) : PlantDriverPlugin(makeGeometricPlant(config)) {}

  static void declareKeys(sdk::KeyTable& keys) {
    const GeometricPlantSettings d;
    keys.choice(
        "discretization", {"euler", "euler_normalized", "exact"}, "euler_normalized",
        "How the plant integrates: eq. 7 as written, eq. 7 then d <- d/|d|, or the exact zero-order-hold "
        "solution.");
    keys.choice(
        "input", {"virtual", "tensions"}, "virtual",
        "virtual: the plant applies (u_s, u_x, u_y) as commanded (the paper's simulation); tensions: it "
        "applies u_s and its own forward mapping of the commanded tensions.");
    keys.vector3("initial_position_mm", "mm", "[0, 0, 0]", "Tip position at t = 0.");
    keys.vector3("initial_direction", "", "[0, 0, 1]",
                 "Tip direction at t = 0 (normalised; must not be zero).");
    keys.integer("substeps", std::to_string(d.substeps), "Integration substeps per control period.")
        .atLeast(1)
        .atMost(1e6);
    keys.number("tube_radius_mm", "mm", sdk::yamlNumber(d.tube_radius_mm),
                "Radius of the tube drawn along the traced path (renders, plots): the 15-gauge needle's.")
        .atLeast(0.0)
        .atMost(50.0);
    declareMappingKeys(keys, "mapping.", "plant");
  }
};

}  // namespace
}  // namespace stylet

STYLET_DRIVER_PLUGIN(stylet::GeometricDriver, "geometric",
                     "The paper's geometric bilinear model (eqs. 1-7) as a plant", "4.0.0",
                     stylet::kSimulatorCapabilities)
