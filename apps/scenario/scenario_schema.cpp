#include "apps/scenario/scenario_schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stylet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KeySpec key(std::string path, ValueKind kind, std::string unit, std::string default_yaml, std::string doc) {
  KeySpec spec;
  spec.path = std::move(path);
  spec.kind = kind;
  spec.unit = std::move(unit);
  spec.default_yaml = std::move(default_yaml);
  spec.doc = std::move(doc);
  return spec;
}

KeySpec& atLeast(KeySpec& s, double minimum, bool exclusive = false) {
  s.minimum = minimum;
  s.minimum_exclusive = exclusive;
  return s;
}

KeySpec choice(std::string path, std::vector<std::string> choices, std::string default_yaml,
               std::string doc) {
  KeySpec s = key(std::move(path), ValueKind::choice, "", std::move(default_yaml), std::move(doc));
  s.choices = std::move(choices);
  return s;
}

KeySpec when(KeySpec s, std::string selector, std::vector<std::string> values) {
  s.only_when_key = std::move(selector);
  s.only_when_values = std::move(values);
  return s;
}

void addMapping(std::vector<KeySpec>& keys, const std::string& section, const std::string& whose,
                const std::string& selector = "", const std::vector<std::string>& values = {}) {
  const std::size_t first = keys.size();
  KeySpec c =
      key(section + ".curvature_per_tension_per_mm_N", ValueKind::number_or_vector3, "1/(mm N)", "3.7e-4",
          "c in kappa_j = c tau_j (eq. 12), one number or one per tendon; the " + whose + "'s own.");
  keys.push_back(atLeast(c, 0.0, true));
  keys.push_back(key(section + ".tendon_angle_offset_rad", ValueKind::number, "rad", "0",
                     "theta_e of eq. 11: tendon j lies at 2 pi j / 3 - theta_e."));
  KeySpec t =
      key(section + ".max_tension_N", ValueKind::number, "N", "7", "Tendons pull with 0 <= tau <= this.");
  keys.push_back(atLeast(t, 0.0, true));
  keys.push_back(
      key(section + ".calibration_file", ValueKind::file, "", "\"\"",
          "A calibration file (stylet-calibration/1) whose per-tendon curves replace the coefficient; "
          "empty for none."));
  if (selector.empty()) return;
  for (std::size_t i = first; i < keys.size(); ++i) keys[i] = when(keys[i], selector, values);
}

KeySpec positive(std::string path, ValueKind kind, std::string unit, std::string default_yaml,
                 std::string doc) {
  KeySpec spec = key(std::move(path), kind, std::move(unit), std::move(default_yaml), std::move(doc));
  return atLeast(spec, 0.0, kind != ValueKind::integer);
}

KeySpec nonNegative(std::string path, ValueKind kind, std::string unit, std::string default_yaml,
                    std::string doc) {
  KeySpec spec = key(std::move(path), kind, std::move(unit), std::move(default_yaml), std::move(doc));
  return atLeast(spec, 0.0);
}

// The multibody plant (plant.driver: multibody); every default says where it comes from.
void addMultibodyPlant(std::vector<KeySpec>& k) {
  const std::size_t first = k.size();
  const std::string s = "plant.stylet.", t = "plant.tissue.", n = "plant.solver.";
  KeySpec shaft_links =
      positive(s + "shaft_link_count", ValueKind::integer, "", "24",
               "Rigid links of the proximal shaft (numerical: refine it in the convergence study).");
  shaft_links.minimum = 1;
  k.push_back(shaft_links);
  k.push_back(
      positive(s + "shaft_link_length_mm", ValueKind::number, "mm", "10",
               "Length of each shaft link; 24 x 10 mm + the articulated section = 280 mm of stylet."));
  k.push_back(positive(s + "shaft_bending_stiffness_N_mm2", ValueKind::number, "N mm^2", "9000",
                       "EI of the shaft: nitinol tube (E 75 GPa, 1.3/0.9 mm: 8100) plus the 15-gauge plastic "
                       "needle (~900)."));
  k.push_back(positive(s + "shaft_torsion_stiffness_N_mm2", ValueKind::number, "N mm^2", "6800",
                       "GJ of the shaft: EI / (1 + nu) with nu = 0.33."));
  k.push_back(
      nonNegative(s + "shaft_tendon_radius_mm", ValueKind::number, "mm", "0",
                  "Tendon distance from the axis in the shaft; 0: they run free in the tube's lumen."));
  KeySpec art_links =
      positive(s + "articulated_link_count", ValueKind::integer, "", "8",
               "Links of the distal articulated section (a physical count: 8 ceramic joints).");
  art_links.minimum = 1;
  k.push_back(art_links);
  k.push_back(positive(s + "articulated_pitch_mm", ValueKind::number, "mm", "5",
                       "Joint-to-joint pitch of the articulated section (40 mm long with 8 links)."));
  k.push_back(
      positive(s + "articulated_bending_stiffness_N_mm2", ValueKind::number, "N mm^2", "980",
               "Equivalent EI of the articulated section (its elastic core); with the tissue defaults it "
               "puts the calibrated c near the paper's 3.7e-4 1/(mm N)."));
  k.push_back(positive(s + "articulated_torsion_stiffness_N_mm2", ValueKind::number, "N mm^2", "740",
                       "Equivalent GJ of the articulated section: EI / (1 + nu)."));
  KeySpec setback = nonNegative(
      s + "via_point_setback_fraction", ValueKind::number, "", "0.2",
      "Routing holes of the articulated links sit this fraction of the pitch from the joints (1 mm: "
      "disk thickness); in the shaft the tendons pass at the joints.");
  setback.maximum = 0.49;
  k.push_back(setback);
  k.push_back(
      nonNegative(s + "tendon_radius_mm", ValueKind::number_or_vector3, "mm", "0.6",
                  "Channel radius of each tendon in the articulated section (routing-disk holes); give "
                  "three to model a channel offset."));
  k.push_back(nonNegative(s + "tendon_friction_coefficient", ValueKind::number_or_vector3, "", "0",
                          "Capstan friction per tendon along its route (tension drops by exp(-mu alpha) past "
                          "each turn alpha)."));
  k.push_back(
      key(s + "tendon_angle_offset_rad", ValueKind::number, "rad", "0",
          "theta_e: tendon j bends the tip like the mapping's tendon j (direction 2 pi j / 3 - theta_e "
          "in the curvature plane)."));
  k.push_back(
      positive(t + "young_modulus_N_mm2", ValueKind::number, "N/mm^2", "0.19", "SimuGel, E ~ 0.19 MPa."));
  k.push_back(
      positive(t + "lateral_stiffness_factor", ValueKind::number, "", "1.3",
               "Lateral spring per unit length k = factor E: a Winkler modulus of order E for a thin rod "
               "in an elastic medium; 1.3 gives k = 0.25 N/mm^2."));
  k.push_back(
      nonNegative(t + "lateral_damping_N_s_per_mm2", ValueKind::number, "N s/mm^2", "0",
                  "Viscous part of the lateral springs per unit length (backward Euler per increment)."));
  k.push_back(
      positive(t + "tip_lateral_stiffness_N_per_mm", ValueKind::number, "N/mm", "2000",
               "Uncut tissue against sideways motion of the tip: a stiff penalty keeping the tip on its "
               "cutting line (numerical: raise it in the convergence study)."));
  k.push_back(positive(
      t + "guide_stiffness_N_per_mm2", ValueKind::number, "N/mm^2", "20",
      "Template grid and needle guide, holding the stylet on the z axis behind the tissue surface."));
  k.push_back(nonNegative(t + "axial_friction_N_per_mm", ValueKind::number, "N/mm", "0.005",
                          "Axial friction along the inserted length (about 1 N at 200 mm in gel)."));
  k.push_back(nonNegative(t + "cutting_force_N", ValueKind::number, "N", "0.3", "Cutting force at the tip."));
  k.push_back(
      nonNegative(t + "pre_inserted_depth_mm", ValueKind::number, "mm", "45",
                  "Stylet already in tissue at t = 0 (straight, as after placing the needle); the tip at "
                  "t = 0 is the origin, the tissue surface lies at z = -this."));
  k.push_back(
      choice("plant.measured_direction", {"path", "tip_link"}, "path",
             "What the plant reports as the tip direction: path, the direction of the last cut segment "
             "(a tracker's estimate from successive tip positions); tip_link, the tip link's axis, which "
             "also swings with tension at rest."));
  k.push_back(positive(n + "max_increment_mm", ValueKind::number, "mm", "0.5",
                       "Stage travel per quasi-static equilibrium."));
  KeySpec samples =
      positive(n + "samples_per_link", ValueKind::integer, "", "2", "Tissue spring stations per link.");
  samples.minimum = 1;
  k.push_back(samples);
  k.push_back(positive(n + "angle_tolerance_rad", ValueKind::number, "rad", "1e-8",
                       "Newton iterations stop when no joint angle changes by more."));
  KeySpec iterations = positive(n + "max_iterations", ValueKind::integer, "", "60",
                                "Newton iterations per increment before the plant reports failure.");
  iterations.minimum = 1;
  k.push_back(iterations);
  for (std::size_t i = first; i < k.size(); ++i) k[i] = when(k[i], "plant.driver", {"multibody"});
}

// Open-loop runs, calibration and the geometric-vs-multibody comparison.
void addOpenLoopAndCalibration(std::vector<KeySpec>& k) {
  KeySpec profile =
      key("open_loop.profile", ValueKind::point_list, "s, mm/s, N", "",
          "Rows [time_s, insertion_speed_mm_per_s, tau_1_N, tau_2_N, tau_3_N], each held until the "
          "next row's time; the first row at 0 s, times increasing.");
  profile.row_width = 5;
  profile.row_meaning = "[time_s, speed_mm_per_s, tau1_N, tau2_N, tau3_N] rows";
  profile.required = true;
  k.push_back(when(profile, "mode", {"open_loop"}));

  const std::size_t calibration_first = k.size();
  const std::string c = "calibration.";
  KeySpec levels =
      positive(c + "tension_levels_N", ValueKind::number_list, "N", "[1, 2, 3, 4, 5, 6, 7]",
               "Tensions of the planar calibration insertions, each on one tendon, others slack.");
  k.push_back(levels);
  KeySpec tendons = nonNegative(c + "tendons", ValueKind::number_list, "", "[1, 2, 3]",
                                "Tendons to calibrate, numbered 1-3 as in the outputs (tendon j bends toward "
                                "2 pi (j - 1) / 3 - theta_e in the curvature plane).");
  tendons.minimum = 1;
  tendons.maximum = 3;
  k.push_back(tendons);
  k.push_back(
      positive(c + "insertion_mm", ValueKind::number, "mm", "150", "Stage travel of each insertion."));
  k.push_back(positive(c + "insertion_speed_mm_per_s", ValueKind::number, "mm/s", "20", "Insertion speed."));
  k.push_back(positive(c + "sample_spacing_mm", ValueKind::number, "mm", "5",
                       "Tip positions are sampled every this much stage travel (as a camera would)."));
  k.push_back(nonNegative(c + "skip_depth_mm", ValueKind::number, "mm", "0",
                          "Stage travel left out of the circle fit at the start of each path."));
  KeySpec fit_max = positive(c + "fit_max_tension_N", ValueKind::number, "N", ".inf",
                             "Only levels up to this enter the fit of c (the linear range).");
  fit_max.allow_infinity = true;
  k.push_back(fit_max);
  k.push_back(positive(c + "linearity_tolerance", ValueKind::number, "", "0.05",
                       "A level whose curvature deviates from c tau by more than this fraction is reported "
                       "as outside the linear range."));
  for (std::size_t i = calibration_first; i < k.size(); ++i) k[i] = when(k[i], "mode", {"calibration"});
  addMapping(k, "compare.mapping", "geometric model in `stylet compare`", "mode", {"open_loop"});
}

std::vector<KeySpec> buildSchema() {
  std::vector<KeySpec> k;
  const auto closed_loop_only = [&k](std::size_t first) {
    for (std::size_t i = first; i < k.size(); ++i) {
      if (k[i].only_when_key.empty()) k[i] = when(k[i], "mode", {"closed_loop"});
    }
  };
  k.push_back(
      key("name", ValueKind::text, "", "", "Scenario name; defaults to the file name without .yaml."));
  k.push_back(key("description", ValueKind::text, "", "\"\"", "Free text."));
  KeySpec ts = key("sample_time_s", ValueKind::number, "s", "0.05", "Control period Ts.");
  k.push_back(atLeast(ts, 0.0, true));
  KeySpec steps = key("steps", ValueKind::integer, "", "210", "Control steps; the run lasts steps * Ts.");
  k.push_back(atLeast(steps, 1));
  k.push_back(
      choice("mode", {"closed_loop", "open_loop", "calibration"}, "closed_loop",
             "closed_loop: the controller plugin steers the plant toward the reference; open_loop: the "
             "plant plays open_loop.profile (no controller, reference or sensor; `stylet run`, "
             "`stylet compare`, `stylet convergence`); calibration: the calibration section "
             "(`stylet calibrate`)."));
  KeySpec duration = key("duration_s", ValueKind::number, "s", "",
                         "Alternative to steps: steps = round(duration_s / Ts). Give one of the two.");
  k.push_back(atLeast(duration, 0.0, true));

  k.push_back(
      key("plant.driver", ValueKind::text, "", "geometric",
          "Driver plugin: a name (libstylet_driver_<name>.so on the plugin path) or a path to a .so."));
  const std::size_t geometric_first = k.size();
  k.push_back(
      choice("plant.discretization", {"euler", "euler_normalized", "exact"}, "euler_normalized",
             "How the geometric plant integrates: eq. 7 as written, eq. 7 then d <- d/|d|, or the exact "
             "zero-order-hold solution."));
  k.push_back(
      choice("plant.input", {"virtual", "tensions"}, "virtual",
             "virtual: the plant applies (u_s, u_x, u_y) as commanded (the paper's simulation); tensions: "
             "it applies u_s and its own forward mapping of the commanded tensions."));
  k.push_back(
      key("plant.initial_position_mm", ValueKind::vector3, "mm", "[0, 0, 0]", "Tip position at t = 0."));
  k.push_back(key("plant.initial_direction", ValueKind::vector3, "", "[0, 0, 1]",
                  "Tip direction at t = 0 (normalised; must not be zero)."));
  KeySpec sub =
      key("plant.substeps", ValueKind::integer, "", "1", "Integration substeps per control period.");
  k.push_back(atLeast(sub, 1));
  for (std::size_t i = geometric_first; i < k.size(); ++i) k[i] = when(k[i], "plant.driver", {"geometric"});
  addMapping(k, "plant.mapping", "plant", "plant.driver", {"geometric"});
  addMultibodyPlant(k);

  const std::size_t controller_first = k.size();
  k.push_back(key("controller.plugin", ValueKind::text, "", "bilinear_mpc",
                  "Controller plugin: a name (libstylet_controller_<name>.so) or a path to a .so."));
  k.push_back(
      choice("controller.input_space", {"virtual", "tensions"}, "virtual",
             "virtual: the paper's MPC over (u_s, u_x, u_y), tensions mapped afterwards; tensions: the "
             "tension-aware MPC over (u_s, tau_1..3) with 0 <= tau <= max_tension_N."));
  KeySpec horizon = key("controller.horizon", ValueKind::integer, "", "5", "Prediction horizon N (stages).");
  horizon.minimum = 1;
  horizon.maximum = 200;
  k.push_back(horizon);
  KeySpec pts = key("controller.sample_time_s", ValueKind::number, "s", "",
                    "Prediction step; defaults to the scenario's sample_time_s.");
  k.push_back(atLeast(pts, 0.0, true));
  k.push_back(choice("controller.prediction_model", {"euler", "euler_normalized", "exact"},
                     "euler_normalized", "Discretization the MPC predicts with."));
  k.push_back(choice("controller.reference_mode", {"preview", "held"}, "preview",
                     "preview: stage i sees p_ref(t_k + i Ts); held: every stage sees p_ref(t_k)."));
  KeySpec q =
      key("controller.position_weight", ValueKind::vector3, "1/mm^2", "[100, 100, 200]", "diag Q of eq. 8.");
  k.push_back(atLeast(q, 0.0));
  KeySpec r = key("controller.virtual_input_weight", ValueKind::vector3, "", "[1, 1, 1]",
                  "diag R of eq. 8 for (u_s [mm/s], u_x, u_y [rad/s]) (virtual input space).");
  k.push_back(atLeast(r, 0.0));
  KeySpec rs = key("controller.tension_space_speed_weight", ValueKind::number, "s^2/mm^2", "1",
                   "Weight on u_s^2 (tension input space).");
  k.push_back(atLeast(rs, 0.0));
  KeySpec rt = key("controller.tension_space_tension_weight", ValueKind::number, "1/N^2", "1e-3",
                   "Weight on |tau|^2 (tension input space); picks the least common-mode tension.");
  k.push_back(atLeast(rt, 0.0));
  k.push_back(
      key("controller.min_insertion_speed_mm_per_s", ValueKind::number, "mm/s", "-1", "Lower bound on u_s."));
  k.push_back(
      key("controller.max_insertion_speed_mm_per_s", ValueKind::number, "mm/s", "24", "Upper bound on u_s."));
  KeySpec br = key("controller.max_bend_rate_rad_per_s", ValueKind::number, "rad/s", "5",
                   "Bound on |u_x| and |u_y| (virtual input space).");
  k.push_back(atLeast(br, 0.0));
  addMapping(k, "controller.mapping", "controller");
  k.push_back(key("controller.solver.algorithm", ValueKind::text, "", "LD_MMA",
                  "NLopt local algorithm, e.g. LD_MMA, LD_LBFGS, LD_SLSQP, LD_CCSAQ."));
  KeySpec xt =
      key("controller.solver.relative_x_tolerance", ValueKind::number, "", "1e-8", "NLopt xtol_rel.");
  k.push_back(atLeast(xt, 0.0));
  KeySpec ft =
      key("controller.solver.relative_cost_tolerance", ValueKind::number, "", "1e-10", "NLopt ftol_rel.");
  k.push_back(atLeast(ft, 0.0));
  KeySpec me = key("controller.solver.max_evaluations", ValueKind::integer, "", "500",
                   "Objective evaluations per solve; the best point so far is used when reached.");
  k.push_back(atLeast(me, 1));
  KeySpec mt =
      key("controller.solver.max_time_s", ValueKind::number, "s", "0", "Wall time per solve; 0 = none.");
  k.push_back(atLeast(mt, 0.0));

  const std::vector<std::string> types = {"fixed", "line", "helix", "sinusoid", "polyline", "csv", "arc"};
  KeySpec rtype = choice("reference.type", types, "", "Kind of reference path.");
  rtype.required = true;
  k.push_back(rtype);
  KeySpec target =
      when(key("reference.target_mm", ValueKind::vector3, "mm", "",
               "The fixed target (fixed), or where the arc ends (arc: the constant-curvature arc from "
               "start_mm tangent to start_direction, travelled at speed_mm_per_s, then held)."),
           "reference.type", {"fixed", "arc"});
  target.required = true;
  k.push_back(target);
  k.push_back(
      when(key("reference.start_mm", ValueKind::vector3, "mm", "[0, 0, 0]", "Where the path starts (t = 0)."),
           "reference.type", {"line", "helix", "sinusoid", "arc"}));
  k.push_back(
      when(key("reference.start_direction", ValueKind::vector3, "", "[0, 0, 1]", "Tangent at the start."),
           "reference.type", {"arc"}));
  k.push_back(when(key("reference.velocity_mm_per_s", ValueKind::vector3, "mm/s", "[0, 0, 20]",
                       "p_ref(t) = start + t velocity."),
                   "reference.type", {"line"}));
  k.push_back(when(key("reference.axial_speed_mm_per_s", ValueKind::number, "mm/s", "20", "Speed along z."),
                   "reference.type", {"sinusoid"}));
  KeySpec radius = when(key("reference.radius_mm", ValueKind::number, "mm", "2.5",
                            "Helix radius; curvature r/(r^2 + (pitch/2 pi)^2). The helix axis is tilted by "
                            "atan(2 pi r / pitch) from z so that the path starts tangent to z."),
                        "reference.type", {"helix"});
  k.push_back(atLeast(radius, 0.0));
  KeySpec pitch =
      when(key("reference.pitch_mm", ValueKind::number, "mm", "250", "Advance along the axis per turn."),
           "reference.type", {"helix"});
  k.push_back(atLeast(pitch, 0.0, true));
  k.push_back(
      when(key("reference.amplitude_mm", ValueKind::vector2, "mm", "[2, 0.8]",
               "x and y amplitudes A of A (1 - cos(2 pi w / wavelength)), w = depth past straight_depth_mm."),
           "reference.type", {"sinusoid"}));
  KeySpec wl =
      when(key("reference.wavelength_mm", ValueKind::vector2, "mm", "[240, 160]", "x and y wavelengths."),
           "reference.type", {"sinusoid"});
  k.push_back(atLeast(wl, 0.0, true));
  KeySpec sd =
      when(key("reference.straight_depth_mm", ValueKind::number, "mm", "0", "Straight run before the waves."),
           "reference.type", {"sinusoid"});
  k.push_back(atLeast(sd, 0.0));
  KeySpec wp = when(key("reference.waypoints_mm", ValueKind::point_list, "mm", "",
                        "Corners of the polyline, travelled at speed_mm_per_s from the first."),
                    "reference.type", {"polyline"});
  wp.required = true;
  k.push_back(wp);
  KeySpec sp = when(key("reference.speed_mm_per_s", ValueKind::number, "mm/s", "20", "Speed along the path."),
                    "reference.type", {"helix", "polyline", "arc"});
  k.push_back(atLeast(sp, 0.0, true));
  KeySpec file = when(key("reference.file", ValueKind::file, "", "",
                          "CSV of timed waypoints: rows time_s,x_mm,y_mm,z_mm, linearly interpolated."),
                      "reference.type", {"csv"});
  file.required = true;
  k.push_back(file);
  KeySpec end =
      key("reference.end_time_s", ValueKind::number, "s", ".inf", "After this the reference holds still.");
  end.allow_infinity = true;
  k.push_back(atLeast(end, 0.0));

  k.push_back(choice("sensor.type", {"ideal", "gaussian"}, "ideal", "What the controller sees of the tip."));
  KeySpec pn =
      when(key("sensor.position_noise_std_mm", ValueKind::number, "mm", "0", "Per-axis position noise."),
           "sensor.type", {"gaussian"});
  k.push_back(atLeast(pn, 0.0));
  KeySpec dn =
      when(key("sensor.direction_noise_std_rad", ValueKind::number, "rad", "0", "Per-axis direction noise."),
           "sensor.type", {"gaussian"});
  k.push_back(atLeast(dn, 0.0));
  KeySpec seed =
      when(key("sensor.seed", ValueKind::integer, "", "1", "Random seed; equal seeds give equal runs."),
           "sensor.type", {"gaussian"});
  k.push_back(atLeast(seed, 0));

  closed_loop_only(controller_first);
  KeySpec smt =
      key("safety.max_tension_N", ValueKind::number, "N", "7", "Host clamp on every commanded tension.");
  k.push_back(atLeast(smt, 0.0, true));
  k.push_back(
      key("safety.max_insertion_speed_mm_per_s", ValueKind::number, "mm/s", "25", "Host clamp on u_s."));
  k.push_back(
      key("safety.min_insertion_speed_mm_per_s", ValueKind::number, "mm/s", "-5", "Host clamp on u_s."));
  KeySpec depth = key("safety.max_depth_mm", ValueKind::number, "mm", "300",
                      "The run stops safely when the tip z or stage travel exceeds this.");
  k.push_back(atLeast(depth, 0.0, true));
  KeySpec force =
      key("safety.max_insertion_force_N", ValueKind::number, "N", "20",
          "The run stops safely when the plant's measured insertion force exceeds this (plants that "
          "measure it, e.g. multibody).");
  k.push_back(atLeast(force, 0.0, true));
  KeySpec deadline =
      key("safety.controller_deadline_s", ValueKind::number, "s", "",
          "Wall time allowed per controller update before a safe stop; defaults to sample_time_s; "
          "0 = none.");
  k.push_back(atLeast(deadline, 0.0));

  addOpenLoopAndCalibration(k);
  k.push_back(
      key("outputs.plots", ValueKind::boolean, "", "true", "Write PNG plots (gnuplot) beside the log."));
  k.push_back(
      nonNegative("outputs.shape_every_steps", ValueKind::integer, "", "10",
                  "centerline.csv gets the plant's whole centerline every this many steps and at the end "
                  "(0: only at the end); twist.csv gets the articulated twist every step."));

  KeySpec pf = key("paper.final_error_mm", ValueKind::number, "mm", "",
                   "The paper's published final error, for display.");
  k.push_back(atLeast(pf, 0.0));
  KeySpec pm =
      key("paper.max_error_mm", ValueKind::number, "mm", "", "The paper's published max error, for display.");
  k.push_back(atLeast(pm, 0.0));
  k.push_back(key("paper.figure", ValueKind::text, "", "", "Where the paper shows it, e.g. \"Fig. 7(a)\"."));
  return k;
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

const std::vector<KeySpec>& scenarioSchema() {
  static const std::vector<KeySpec> schema = buildSchema();
  return schema;
}

const KeySpec* findKeySpec(const std::string& path) {
  for (const KeySpec& spec : scenarioSchema()) {
    if (spec.path == path) return &spec;
  }
  return nullptr;
}

bool isSchemaSection(const std::string& path) {
  const std::string prefix = path + ".";
  for (const KeySpec& spec : scenarioSchema()) {
    if (spec.path.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::vector<std::string> sectionKeys(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> keys;
  for (const KeySpec& spec : scenarioSchema()) {
    if (spec.path.rfind(prefix, 0) != 0) continue;
    const std::string rest = spec.path.substr(prefix.size());
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), first) == keys.end()) keys.push_back(first);
  }
  return keys;
}

std::string describeExpected(const KeySpec& spec) {
  std::string range;
  if (std::isfinite(spec.minimum))
    range += (spec.minimum_exclusive ? " > " : " >= ") + formatNumber(spec.minimum);
  if (std::isfinite(spec.maximum))
    range += (range.empty() ? " <= " : " and <= ") + formatNumber(spec.maximum);
  std::string text;
  switch (spec.kind) {
    case ValueKind::number:
      text = "a finite number" + range;
      break;
    case ValueKind::integer:
      text = "an integer" + range;
      break;
    case ValueKind::text:
      text = "a string";
      break;
    case ValueKind::boolean:
      text = "true or false";
      break;
    case ValueKind::choice: {
      text = "one of";
      for (std::size_t i = 0; i < spec.choices.size(); ++i) text += (i ? ", " : " ") + spec.choices[i];
      break;
    }
    case ValueKind::vector2:
      text = "a list of 2 finite numbers" + (range.empty() ? "" : " each" + range);
      break;
    case ValueKind::vector3:
      text = "a list of 3 finite numbers" + (range.empty() ? "" : " each" + range);
      break;
    case ValueKind::number_or_vector3:
      text = "a finite number or a list of 3" + (range.empty() ? "" : ", each" + range);
      break;
    case ValueKind::point_list:
      text = "a list of " + spec.row_meaning;
      break;
    case ValueKind::number_list:
      text = "a list of finite numbers" + (range.empty() ? "" : " each" + range);
      break;
    case ValueKind::file:
      text = "a file path";
      break;
  }
  if (!spec.unit.empty()) text += " (" + spec.unit + ")";
  return text;
}

std::string scenarioSchemaMarkdown() {
  std::ostringstream out;
  out << "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n";
  for (const KeySpec& spec : scenarioSchema()) {
    std::string type = describeExpected(spec);
    if (!spec.unit.empty()) type = type.substr(0, type.rfind(" ("));
    std::string default_text =
        spec.required ? "required" : (spec.default_yaml.empty() ? "none" : spec.default_yaml);
    std::string doc = spec.doc;
    if (!spec.only_when_key.empty()) {
      doc += " Only with " + spec.only_when_key + ":";
      for (std::size_t i = 0; i < spec.only_when_values.size(); ++i)
        doc += (i ? ", " : " ") + spec.only_when_values[i];
      doc += ".";
    }
    out << "| `" << spec.path << "` | " << type << " | " << (spec.unit.empty() ? "-" : spec.unit) << " | `"
        << default_text << "` | " << doc << " |\n";
  }
  return out.str();
}

}  // namespace stylet
