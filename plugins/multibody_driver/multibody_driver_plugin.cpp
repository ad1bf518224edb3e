// The Simbody multibody stylet in the tissue spring field as a driver plugin. Every key's default comes from
// the parameter structs (simulation/multibody/multibody_parameters.hpp), so it is written once.

#include "plugins/plant_driver_plugin.hpp"
#include "plugins/plugin_config.hpp"
#include "simulation/multibody/multibody_plant.hpp"

namespace stylet {
namespace {

using sdk::yamlNumber;

std::string yamlVector(const Eigen::Vector3d& v) { return sdk::yamlVector3(v(0), v(1), v(2)); }

void declareGeometryKeys(sdk::KeyTable& k) {
  const StyletGeometry d;
  const std::string s = "stylet.";
  k.integer(s + "shaft_link_count", std::to_string(d.shaft_link_count),
            "Rigid links of the proximal shaft (numerical: refine it in the convergence study).")
      .atLeast(1)
      .atMost(2000);
  k.number(s + "shaft_link_length_mm", "mm", yamlNumber(d.shaft_link_length_mm),
           "Length of each shaft link; 24 x 10 mm + the articulated section = 280 mm of stylet.")
      .above(0.0)
      .atMost(1000.0);
  k.number(
       s + "shaft_bending_stiffness_N_mm2", "N mm^2", yamlNumber(d.shaft_bending_stiffness_N_mm2),
       "EI of the shaft: nitinol tube (E 75 GPa, 1.3/0.9 mm: 8100) plus the 15-gauge plastic needle (~900).")
      .above(0.0)
      .atMost(1e9);
  k.number(s + "shaft_torsion_stiffness_N_mm2", "N mm^2", yamlNumber(d.shaft_torsion_stiffness_N_mm2),
           "GJ of the shaft: EI / (1 + nu) with nu = 0.33.")
      .above(0.0)
      .atMost(1e9);
  k.number(s + "shaft_tendon_radius_mm", "mm", yamlNumber(d.shaft_tendon_radius_mm),
           "Tendon distance from the axis in the shaft; 0: they run free in the tube's lumen.")
      .atLeast(0.0)
      .atMost(10.0);
  k.integer(s + "articulated_link_count", std::to_string(d.articulated_link_count),
            "Links of the distal articulated section (a physical count: 8 ceramic joints).")
      .atLeast(1)
      .atMost(1000);
  k.number(s + "articulated_pitch_mm", "mm", yamlNumber(d.articulated_pitch_mm),
           "Joint-to-joint pitch of the articulated section (40 mm long with 8 links).")
      .above(0.0)
      .atMost(100.0);
  k.number(
       s + "articulated_bending_stiffness_N_mm2", "N mm^2", yamlNumber(d.articulated_bending_stiffness_N_mm2),
       "Equivalent EI of the articulated section (its elastic core); with the tissue defaults it puts the "
       "calibrated c near the paper's 3.7e-4 1/(mm N).")
      .above(0.0)
      .atMost(1e9);
  k.number(s + "articulated_torsion_stiffness_N_mm2", "N mm^2",
           yamlNumber(d.articulated_torsion_stiffness_N_mm2),
           "Equivalent GJ of the articulated section: EI / (1 + nu).")
      .above(0.0)
      .atMost(1e9);
  k.number(
       s + "via_point_setback_fraction", "", yamlNumber(d.via_point_setback_fraction),
       "Routing holes of the articulated links sit this fraction of the pitch from the joints (1 mm: disk "
       "thickness); in the shaft the tendons pass at the joints.")
      .atLeast(0.0)
      .atMost(0.49);
  k.boolean(
      s + "junction_disk", d.junction_disk ? "true" : "false",
      "A routing disk at the shaft's end (via_point_setback_fraction x pitch before the first articulated "
      "joint) brings the tendons to their articulated radius there, so that joint bends with the others; "
      "false: the tendons leave the axis after it (the first round's routing; that joint takes no "
      "tendon moment).");
  k.numberOrVector3(
       s + "tendon_radius_mm", "mm", yamlVector(d.tendon_radius_mm),
       "Channel radius of each tendon in the articulated section (routing-disk holes); give three to "
       "model a channel offset.")
      .atLeast(0.0)
      .atMost(10.0);
  k.numberOrVector3(
       s + "tendon_friction_coefficient", "", yamlVector(d.tendon_friction_coefficient),
       "Capstan friction per tendon along its route (tension drops by exp(-mu alpha) past each turn "
       "alpha).")
      .atLeast(0.0)
      .atMost(10.0);
  k.boolean(s + "tendon_friction_hysteresis", d.tendon_friction_hysteresis ? "true" : "false",
            "Capstan losses that follow the tendon's sliding: while its tension rises it loses tension "
            "distally (exp(-mu alpha) per turn), while it falls the distal tension exceeds the commanded one "
            "(exp(+mu alpha)): the same command bends less after pulling than after releasing. false: always "
            "the pulling losses.");
  k.number(
       s + "tendon_angle_offset_rad", "rad", yamlNumber(d.tendon_angle_offset_rad),
       "theta_e: tendon j bends the tip like the mapping's tendon j (direction 2 pi j / 3 - theta_e in the "
       "curvature plane).")
      .atLeast(-100.0)
      .atMost(100.0);
  k.number(s + "outer_radius_mm", "mm", yamlNumber(d.outer_radius_mm),
           "Drawing only (renders, shape): the stylet's outer radius (nitinol tube, 1.3 mm).")
      .above(0.0)
      .atMost(10.0);
  k.number(s + "disk_radius_mm", "mm", yamlNumber(d.disk_radius_mm),
           "Drawing only: radius of the articulated section's routing disks.")
      .above(0.0)
      .atMost(10.0);
}

void declareTissueKeys(sdk::KeyTable& k) {
  const TissueParameters d;
  const std::string t = "tissue.";
  k.number(t + "young_modulus_N_mm2", "N/mm^2", yamlNumber(d.young_modulus_N_mm2),
           "Source: the paper's phantom (Kheradmand et al., Sec. V: SimuGel 3, E = 0.19 MPa). "
           "scenarios/studies/tissue.yaml runs 0.02-0.19 (a soft, prostate-like tissue to the phantom).")
      .above(0.0)
      .atMost(1e5);
  k.number(t + "lateral_stiffness_factor", "", yamlNumber(d.lateral_stiffness_factor),
           "Lateral spring per unit length k = factor E. Chosen: a Winkler modulus of order E for a thin rod "
           "in an elastic medium (Vesic's beam-on-half-space modulus, doubled for a rod embedded on both "
           "sides, gives about 0.7 E for the 1.3 mm stylet in the phantom); 1.3 gives k = 0.25 N/mm^2, the "
           "first value tried, not fitted (c ends 5.5 % above the paper's).")
      .above(0.0)
      .atMost(1e3);
  k.number(t + "lateral_damping_N_s_per_mm2", "N s/mm^2", yamlNumber(d.lateral_damping_N_s_per_mm2),
           "Viscous part of the lateral springs per unit length (backward Euler per increment). Chosen: 0, "
           "gel treated as elastic at insertion speeds.")
      .atLeast(0.0)
      .atMost(1e6);
  k.number(t + "tip_lateral_stiffness_N_per_mm", "N/mm", yamlNumber(d.tip_lateral_stiffness_N_per_mm),
           "Uncut tissue against sideways motion of the tip: a stiff penalty keeping the tip on its cutting "
           "line. "
           "Numerical, not physical: large against the tissue springs; scenarios/studies/convergence.yaml "
           "reports "
           "the default's distance from the rigid limit (0.027 mm at 7 N).")
      .above(0.0)
      .atMost(1e9);
  k.choice(
      t + "tip_model", {"cutting_line", "force_balance"}, "cutting_line",
      "What sets the direction the tip cuts in. cutting_line: its own heading (the mean over each "
      "increment), the tip held there by tip_lateral_stiffness_N_per_mm (the first round's rule). "
      "force_balance: the cut leaves the heading by the angle at which the uncut tissue's resistance to "
      "off-axis cutting (tip_off_axis_stiffness_factor_mm2 x E, N/rad) balances the lateral force on the "
      "tip, so stiff and soft tissue deflect the cut differently (docs/multibody.md).");
  k.number(
       t + "tip_off_axis_stiffness_factor_mm2", "mm^2", yamlNumber(d.tip_off_axis_stiffness_factor_mm2),
       "force_balance: the lateral force per radian [N/rad] the tip cuts off its own axis is this x E. "
       "Chosen, of order d^2 for the d = 1.3 mm tip: the punch stiffness ~E d of an elastic medium "
       "under the tip, over a tip about d long. Not measured; scenarios/studies/tip_model.yaml varies it.")
      .above(0.0)
      .atMost(1e9);
  k.number(t + "guide_stiffness_N_per_mm2", "N/mm^2", yamlNumber(d.guide_stiffness_N_per_mm2),
           "Template grid and needle guide, holding the stylet on the z axis behind the tissue surface. "
           "Numerical: a penalty for a rigid guide (0.034 mm from the rigid limit at 7 N, "
           "scenarios/studies/convergence.yaml).")
      .above(0.0)
      .atMost(1e9);
  k.number(t + "axial_friction_N_per_mm", "N/mm", yamlNumber(d.axial_friction_N_per_mm),
           "Axial friction along the inserted length. Chosen, not measured: about 1 N at 200 mm, the order "
           "of a thin needle's insertion force in soft gel; it only sets the insertion force, not the path.")
      .atLeast(0.0)
      .atMost(1e3);
  k.number(t + "coulomb_friction_coefficient", "", yamlNumber(d.coulomb_friction_coefficient),
           "Coulomb friction on top of the constant part: mu times each tissue spring's lateral (normal) "
           "force, along the stylet against its sliding (regularised over 0.01 mm of travel per increment), "
           "so steering and stiffer tissue raise the insertion force. 0: the first round's constant friction "
           "alone. Not measured; needle-gel friction coefficients are of order 0.1-0.5.")
      .atLeast(0.0)
      .atMost(10.0);
  k.number(t + "cutting_force_N", "N", yamlNumber(d.cutting_force_N),
           "Cutting force at the tip, against its heading. Chosen, "
           "not measured (with the friction it sets the insertion force).")
      .atLeast(0.0)
      .atMost(1e3);
  k.number(
       t + "pre_inserted_depth_mm", "mm", yamlNumber(d.pre_inserted_depth_mm),
       "Stylet already in tissue at t = 0 (straight, as after placing the needle); the tip at t = 0 is the "
       "origin, the tissue surface lies at z = -this. Chosen: the articulated section (40 mm) starts in "
       "tissue.")
      .atLeast(0.0)
      .atMost(1e4);
}

void declareSolverKeys(sdk::KeyTable& k) {
  const QuasiStaticSettings d;
  const std::string n = "solver.";
  k.number(n + "max_increment_mm", "mm", yamlNumber(d.max_increment_mm),
           "Stage travel per quasi-static equilibrium.")
      .above(0.0)
      .atMost(100.0);
  k.integer(n + "samples_per_link", std::to_string(d.samples_per_link), "Tissue spring stations per link.")
      .atLeast(1)
      .atMost(64);
  k.number(n + "angle_tolerance_rad", "rad", yamlNumber(d.angle_tolerance_rad),
           "Newton iterations stop when no joint angle changes by more.")
      .above(0.0)
      .atMost(1.0);
  k.integer(n + "max_iterations", std::to_string(d.max_iterations),
            "Newton iterations per increment before the plant reports failure.")
      .atLeast(1)
      .atMost(100000);
}

void declareDynamicsKeys(sdk::KeyTable& k) {
  const DynamicSettings d;
  k.choice(
      "multibody.formulation", {"quasi_static", "dynamic"}, "quasi_static",
      "quasi_static: one equilibrium per stage increment (fast, the default); dynamic: Simbody integrates "
      "the same stylet with inertia (link masses from nitinol tubes, in tonnes for mm-N-s), the "
      "cross-check of the quasi-static assumption (0.1-0.3x real time; docs/multibody.md). The dynamic "
      "formulation needs tissue.lateral_damping_N_s_per_mm2 = 0.");
  const std::string n = "dynamics.";
  k.number(n + "mass_scale", "", yamlNumber(d.mass_scale),
           "Multiplies every link's mass and inertia (dynamic formulation): larger runs faster and further "
           "from the real stylet.")
      .above(0.0)
      .atMost(1e9);
  k.number(n + "damping_time_s", "s", yamlNumber(d.damping_time_s),
           "Joint damping c = this x joint stiffness, per joint angle (dynamic formulation; Rayleigh, "
           "stiffness-proportional; chosen to damp the bending modes above ~1e4 rad/s).")
      .atLeast(0.0)
      .atMost(1e3);
  k.number(n + "accuracy", "", yamlNumber(d.accuracy),
           "Relative error tolerance of the dynamic formulation's integrator (CPodes BDF).")
      .above(0.0)
      .atMost(0.1);
}

StyletGeometry readGeometry(const sdk::Config& c) {
  StyletGeometry g;
  const std::string s = "stylet.";
  g.shaft_link_count = static_cast<int>(c.integer(s + "shaft_link_count"));
  g.shaft_link_length_mm = c.number(s + "shaft_link_length_mm");
  g.shaft_bending_stiffness_N_mm2 = c.number(s + "shaft_bending_stiffness_N_mm2");
  g.shaft_torsion_stiffness_N_mm2 = c.number(s + "shaft_torsion_stiffness_N_mm2");
  g.shaft_tendon_radius_mm = c.number(s + "shaft_tendon_radius_mm");
  g.articulated_link_count = static_cast<int>(c.integer(s + "articulated_link_count"));
  g.articulated_pitch_mm = c.number(s + "articulated_pitch_mm");
  g.articulated_bending_stiffness_N_mm2 = c.number(s + "articulated_bending_stiffness_N_mm2");
  g.articulated_torsion_stiffness_N_mm2 = c.number(s + "articulated_torsion_stiffness_N_mm2");
  g.via_point_setback_fraction = c.number(s + "via_point_setback_fraction");
  g.tendon_radius_mm = toVector3(c.vector3(s + "tendon_radius_mm"));
  g.tendon_friction_coefficient = toVector3(c.vector3(s + "tendon_friction_coefficient"));
  g.tendon_friction_hysteresis = c.boolean(s + "tendon_friction_hysteresis");
  g.junction_disk = c.boolean(s + "junction_disk");
  g.tendon_angle_offset_rad = c.number(s + "tendon_angle_offset_rad");
  g.outer_radius_mm = c.number(s + "outer_radius_mm");
  g.disk_radius_mm = c.number(s + "disk_radius_mm");
  return g;
}

TissueParameters readTissue(const sdk::Config& c) {
  TissueParameters t;
  const std::string p = "tissue.";
  t.young_modulus_N_mm2 = c.number(p + "young_modulus_N_mm2");
  t.lateral_stiffness_factor = c.number(p + "lateral_stiffness_factor");
  t.lateral_damping_N_s_per_mm2 = c.number(p + "lateral_damping_N_s_per_mm2");
  t.tip_lateral_stiffness_N_per_mm = c.number(p + "tip_lateral_stiffness_N_per_mm");
  t.tip_model =
      c.text(p + "tip_model") == "force_balance" ? TipCutModel::force_balance : TipCutModel::cutting_line;
  t.tip_off_axis_stiffness_factor_mm2 = c.number(p + "tip_off_axis_stiffness_factor_mm2");
  t.guide_stiffness_N_per_mm2 = c.number(p + "guide_stiffness_N_per_mm2");
  t.axial_friction_N_per_mm = c.number(p + "axial_friction_N_per_mm");
  t.cutting_force_N = c.number(p + "cutting_force_N");
  t.coulomb_friction_coefficient = c.number(p + "coulomb_friction_coefficient");
  t.pre_inserted_depth_mm = c.number(p + "pre_inserted_depth_mm");
  return t;
}

std::unique_ptr<PlantDriver> makeMultibodyPlant(const sdk::Config& config) {
  MultibodyPlantSettings settings;
  settings.geometry = readGeometry(config);
  settings.tissue = readTissue(config);
  settings.solver.max_increment_mm = config.number("solver.max_increment_mm");
  settings.solver.samples_per_link = static_cast<int>(config.integer("solver.samples_per_link"));
  settings.solver.angle_tolerance_rad = config.number("solver.angle_tolerance_rad");
  settings.solver.max_iterations = static_cast<int>(config.integer("solver.max_iterations"));
  settings.measured_direction =
      config.text("measured_direction") == "path" ? MeasuredDirection::path : MeasuredDirection::tip_link;
  settings.formulation = config.text("multibody.formulation") == "dynamic"
                             ? MultibodyFormulation::dynamic
                             : MultibodyFormulation::quasi_static;
  settings.dynamics.mass_scale = config.number("dynamics.mass_scale");
  settings.dynamics.damping_time_s = config.number("dynamics.damping_time_s");
  settings.dynamics.accuracy = config.number("dynamics.accuracy");
  try {
    return std::make_unique<MultibodyPlant>(settings);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("plant: ") + e.what());
  }
}

class MultibodyDriver final : public PlantDriverPlugin {
 public:
  explicit MultibodyDriver(const sdk::Config& config) : PlantDriverPlugin(makeMultibodyPlant(config)) {}

  static void declareKeys(sdk::KeyTable& keys) {
    declareGeometryKeys(keys);
    declareTissueKeys(keys);
    keys.choice(
        "measured_direction", {"path", "tip_link"}, "path",
        "What the plant reports as the tip direction: path, the direction of the last cut segment (a "
        "tracker's estimate from successive tip positions); tip_link, the tip link's axis, which also "
        "swings with tension at rest.");
    declareSolverKeys(keys);
    declareDynamicsKeys(keys);
  }
};

}  // namespace
}  // namespace stylet

STYLET_DRIVER_PLUGIN(stylet::MultibodyDriver, "multibody",
                     "Articulated stylet (spherical joints, tendons) in a tissue spring field, quasi-static "
                     "or Simbody dynamics",
                     "4.2.0", stylet::kSimulatorCapabilities)
