// The Simbody multibody stylet in the tissue spring field as a driver plugin.

#include "plugins/driver_adapter.hpp"
#include "simulation/multibody/multibody_plant.hpp"

namespace stylet {
namespace {

StyletGeometry readGeometry(const YAML::Node& node, const std::string& p) {
  StyletGeometry g;
  g.shaft_link_count = readInteger(node, "shaft_link_count", p);
  g.shaft_link_length_mm = readNumber(node, "shaft_link_length_mm", p);
  g.shaft_bending_stiffness_N_mm2 = readNumber(node, "shaft_bending_stiffness_N_mm2", p);
  g.shaft_torsion_stiffness_N_mm2 = readNumber(node, "shaft_torsion_stiffness_N_mm2", p);
  g.shaft_tendon_radius_mm = readNumber(node, "shaft_tendon_radius_mm", p);
  g.articulated_link_count = readInteger(node, "articulated_link_count", p);
  g.articulated_pitch_mm = readNumber(node, "articulated_pitch_mm", p);
  g.articulated_bending_stiffness_N_mm2 = readNumber(node, "articulated_bending_stiffness_N_mm2", p);
  g.articulated_torsion_stiffness_N_mm2 = readNumber(node, "articulated_torsion_stiffness_N_mm2", p);
  g.via_point_setback_fraction = readNumber(node, "via_point_setback_fraction", p);
  g.tendon_radius_mm = readNumberOrVector3(node, "tendon_radius_mm", p);
  g.tendon_friction_coefficient = readNumberOrVector3(node, "tendon_friction_coefficient", p);
  g.tendon_angle_offset_rad = readNumber(node, "tendon_angle_offset_rad", p);
  return g;
}

TissueParameters readTissue(const YAML::Node& node, const std::string& p) {
  TissueParameters t;
  t.young_modulus_N_mm2 = readNumber(node, "young_modulus_N_mm2", p);
  t.lateral_stiffness_factor = readNumber(node, "lateral_stiffness_factor", p);
  t.lateral_damping_N_s_per_mm2 = readNumber(node, "lateral_damping_N_s_per_mm2", p);
  t.tip_lateral_stiffness_N_per_mm = readNumber(node, "tip_lateral_stiffness_N_per_mm", p);
  t.guide_stiffness_N_per_mm2 = readNumber(node, "guide_stiffness_N_per_mm2", p);
  t.axial_friction_N_per_mm = readNumber(node, "axial_friction_N_per_mm", p);
  t.cutting_force_N = readNumber(node, "cutting_force_N", p);
  t.pre_inserted_depth_mm = readNumber(node, "pre_inserted_depth_mm", p);
  return t;
}

QuasiStaticSettings readSolver(const YAML::Node& node, const std::string& p) {
  QuasiStaticSettings s;
  s.max_increment_mm = readNumber(node, "max_increment_mm", p);
  s.samples_per_link = readInteger(node, "samples_per_link", p);
  s.angle_tolerance_rad = readNumber(node, "angle_tolerance_rad", p);
  s.max_iterations = readInteger(node, "max_iterations", p);
  return s;
}

std::unique_ptr<PlantDriver> makeMultibodyPlant(const YAML::Node& config) {
  MultibodyPlantSettings settings;
  settings.geometry = readGeometry(config["stylet"], "plant.stylet");
  settings.tissue = readTissue(config["tissue"], "plant.tissue");
  settings.solver = readSolver(config["solver"], "plant.solver");
  const std::string direction = readString(config, "measured_direction", "plant");
  if (direction != "path" && direction != "tip_link")
    throw ConfigError("plant.measured_direction: expected path or tip_link");
  settings.measured_direction = direction == "path" ? MeasuredDirection::path : MeasuredDirection::tip_link;
  try {
    return std::make_unique<MultibodyPlant>(settings);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("plant: ") + e.what());
  }
}

stylet_driver_api makeApi() {
  stylet_driver_api api{};
  fillDriverApi(
      api, "multibody",
      "Simbody articulated stylet (spherical joints, tendons) in a tissue spring field, quasi-static",
      &makeMultibodyPlant);
  return api;
}

const stylet_driver_api kApi = makeApi();

}  // namespace
}  // namespace stylet

extern "C" STYLET_EXPORT const stylet_driver_api* stylet_driver_entry(void) { return &stylet::kApi; }
