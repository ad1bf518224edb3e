// The keys the host itself reads: everything but the plugins' own sections.

#include "apps/scenario/host_scenario_keys.hpp"

#include <algorithm>

#include "apps/camera/camera_tip_sensor.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "hardware/emulated_actuators.hpp"
#include "hardware/fault_plan.hpp"
#include "stylet/plugin_sdk.hpp"

namespace stylet {
namespace {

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
  for (KeySpec& spec : keySpecsOf(compareMappingKeys(), "compare.mapping", "mode", {"open_loop"}))
    k.push_back(std::move(spec));
}

// The scenario itself: name, timing, mode and which plugins.
std::vector<KeySpec> topLevelKeys() {
  std::vector<KeySpec> k;
  k.push_back(
      key("name", ValueKind::text, "", "", "Scenario name; defaults to the file name without .yaml."));
  k.push_back(key("description", ValueKind::text, "", "\"\"", "Free text."));
  KeySpec ts = key("sample_time_s", ValueKind::number, "s", "0.05", "Control period Ts.");
  k.push_back(atLeast(ts, 0.0, true));
  KeySpec steps = key("steps", ValueKind::integer, "", "210", "Control steps; the run lasts steps * Ts.");
  steps.maximum = 1e8;
  k.push_back(atLeast(steps, 1));
  k.push_back(
      choice("mode", {"closed_loop", "open_loop", "calibration"}, "closed_loop",
             "closed_loop: the controller plugin steers the plant toward the reference; open_loop: the "
             "plant plays open_loop.profile (no controller, reference or sensor; `stylet run`, "
             "`stylet compare`); calibration: the calibration section "
             "(`stylet calibrate`)."));
  KeySpec duration = key("duration_s", ValueKind::number, "s", "",
                         "Alternative to steps: steps = round(duration_s / Ts). Give one of the two.");
  k.push_back(atLeast(duration, 0.0, true));

  k.push_back(
      key("plant.driver", ValueKind::text, "", "geometric",
          "Driver plugin: a name (libstylet_driver_<name>.so on the plugin path) or a path to a .so."));
  k.push_back(when(key("controller.plugin", ValueKind::text, "", "bilinear_mpc",
                       "Controller plugin: a name (libstylet_controller_<name>.so) or a path to a .so."),
                   "mode", {"closed_loop"}));
  return k;
}

// reference: the path the controller is asked to follow.
void addReferenceKeys(std::vector<KeySpec>& k) {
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
}

KeySpec& within(KeySpec& s, double minimum, double maximum) {
  s.minimum = minimum;
  s.maximum = maximum;
  return s;
}

// sensor.type camera: the synthetic bench camera and the tip tracker (apps/camera/camera_tip_sensor.hpp).
void addCameraSensorKeys(std::vector<KeySpec>& k) {
  const auto camera = [&](KeySpec spec) { k.push_back(when(std::move(spec), "sensor.type", {"camera"})); };
  const CameraSensorSettings d;
  const TrackerSettings t;
  KeySpec views = key("sensor.views", ValueKind::integer, "", "1",
                      "1: the webcam above the phantom, the tip located on the motion plane (planar runs, "
                      "u_y = 0, as the paper's experiments); 2: that webcam and one from the side, the tip "
                      "triangulated (3-D).");
  camera(within(views, 1, 2));
  camera(key("sensor.true_camera_file", ValueKind::file, "", "",
             "Camera file (stylet-camera/1) of the cameras that render the frames; empty: the bench's "
             "(640x480, 60 degree view, 210 mm away, mild barrel distortion)."));
  camera(key("sensor.camera_file", ValueKind::file, "", "",
             "Camera file the tracker uses, e.g. one written by `stylet camera-calibrate`; empty: the true "
             "cameras (perfect calibration)."));
  KeySpec rate = key("sensor.frame_rate_hz", ValueKind::number, "Hz", sdk::yamlNumber(d.frame_rate_hz),
                     "Camera frame rate.");
  camera(within(rate, 0.1, 1000.0));
  KeySpec latency =
      key("sensor.latency_frames", ValueKind::integer, "frames", std::to_string(d.latency_frames),
          "A frame reaches the controller this many frame periods after its exposure ended.");
  camera(within(latency, 0, 100));
  KeySpec sub = key("sensor.exposure_subframes", ValueKind::integer, "", std::to_string(d.exposure_subframes),
                    "Motion blur: each frame is the mean of this many renders over the exposure (1: none).");
  camera(within(sub, 1, 16));
  KeySpec exposure =
      key("sensor.exposure_s", ValueKind::number, "s", sdk::yamlNumber(d.exposure_s),
          "Exposure time, ending at the frame's time stamp (matters with exposure_subframes > 1).");
  camera(within(exposure, 0.0, 1.0));
  KeySpec noise =
      key("sensor.pixel_noise_std", ValueKind::number, "8-bit levels", sdk::yamlNumber(d.pixel_noise_std),
          "Gaussian noise added to every channel of every pixel.");
  camera(within(noise, 0.0, 100.0));
  KeySpec lost =
      key("sensor.max_lost_s", ValueKind::number, "s", sdk::yamlNumber(d.max_lost_s),
          "A tip the tracker has lost (no needle, several candidates, outside the image) for longer "
          "than this stops the run safely.");
  camera(atLeast(lost, 0.0, true));
  camera(key("sensor.plane_point_mm", ValueKind::vector3, "mm", "[0, 0, 0]",
             "A point of the plane the needle moves in (one view)."));
  camera(key("sensor.plane_normal", ValueKind::vector3, "", "[1, 0, 0]",
             "Normal of that plane (one view); the default is the paper's planar motion, x = 0."));
  camera(key("sensor.entry_point_mm", ValueKind::vector3, "mm", "[0, 0, 0]",
             "Where the needle enters the phantom (the template hole)."));
  camera(
      key("sensor.insertion_direction", ValueKind::vector3, "", "[0, 0, 1]",
          "The direction of insertion at the entry point: the tip is the needle's end farthest along it as "
          "each camera sees it."));
  KeySpec radius =
      key("sensor.needle_radius_mm", ValueKind::number, "mm", sdk::yamlNumber(d.needle_radius_mm),
          "Outer radius of the needle as the camera sees it (corrects for its end face).");
  camera(within(radius, 0.01, 10.0));
  camera(key("sensor.tracker.channel_weights", ValueKind::vector3, "", "[-0.333333, -0.333333, -0.333333]",
             "RGB decomposition: score = channel_offset + weights . (r, g, b) in 8-bit levels; the default "
             "scores darkness (a dark needle in a light phantom)."));
  KeySpec offset = key("sensor.tracker.channel_offset", ValueKind::number, "8-bit levels",
                       sdk::yamlNumber(t.channel_offset), "Offset of the score.");
  camera(within(offset, -2550.0, 2550.0));
  KeySpec threshold = key("sensor.tracker.threshold", ValueKind::number, "8-bit levels",
                          sdk::yamlNumber(t.threshold), "Pixels scoring above it are needle.");
  threshold.minimum = 0.0;
  threshold.minimum_exclusive = true;
  threshold.maximum = 255.0;
  camera(threshold);
  KeySpec opening = key("sensor.tracker.opening_radius_px", ValueKind::integer, "px",
                        std::to_string(t.opening_radius_px), "Morphological opening of the mask (0: none).");
  camera(within(opening, 0, 10));
  KeySpec area = key("sensor.tracker.min_area_px", ValueKind::integer, "px", std::to_string(t.min_area_px),
                     "Smaller components are noise.");
  camera(within(area, 1, 1e6));
  KeySpec gap = key("sensor.tracker.max_gap_px", ValueKind::number, "px", sdk::yamlNumber(t.max_gap_px),
                    "Pieces of one needle (hidden in between) may be this far apart.");
  camera(within(gap, 0.0, 1e4));
  KeySpec border =
      key("sensor.tracker.border_margin_px", ValueKind::number, "px", sdk::yamlNumber(t.border_margin_px),
          "A tip this close to the image border counts as outside the image (lost).");
  camera(within(border, 0.0, 1e3));
  KeySpec axis =
      key("sensor.tracker.axis_length_px", ValueKind::number, "px", sdk::yamlNumber(t.axis_length_px),
          "Length of needle behind the tip used for its axis and the sub-pixel end.");
  camera(within(axis, 6.0, 200.0));
}

// sensor: what the controller sees of the tip.
void addSensorKeys(std::vector<KeySpec>& k) {
  k.push_back(choice("sensor.type", {"ideal", "gaussian", "camera"}, "ideal",
                     "What the controller sees of the tip: the truth, the truth with Gaussian noise, or the "
                     "bench camera (rendered frames and the tip tracker)."));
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
           "sensor.type", {"gaussian", "camera"});
  k.push_back(atLeast(seed, 0));
  addCameraSensorKeys(k);
}

// safety: the host's limits between controller and plant, for every driver.
void addSafetyKeys(std::vector<KeySpec>& k) {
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
  KeySpec failures =
      key("safety.max_solver_failure_fraction", ValueKind::number, "", "0.1",
          "A run in which the controller reports no converged solution on more than this share "
          "of its steps ends as failed (exit 1), even though each command was usable.");
  failures.maximum = 1.0;
  k.push_back(atLeast(failures, 0.0));
  KeySpec rate =
      positive("safety.max_tension_rate_N_per_s", ValueKind::number, "N/s", ".inf",
               "Host limit on how fast a commanded tension may change from one command to the next.");
  rate.allow_infinity = true;
  k.push_back(rate);
  k.push_back(key("safety.workspace_min_mm", ValueKind::vector3, "mm", "[-150, -150, -50]",
                  "Lower corner of the box the tip must stay in; outside it the run stops safely."));
  k.push_back(key("safety.workspace_max_mm", ValueKind::vector3, "mm", "[150, 150, 400]",
                  "Upper corner of the tip's workspace box."));
  k.push_back(
      positive("safety.tension_tolerance_N", ValueKind::number, "N", "1",
               "Measured and commanded tensions (plants that measure them) may differ by this much..."));
  k.push_back(
      nonNegative("safety.tension_disagreement_s", ValueKind::number, "s", "0.25",
                  "...for at most this long; longer (a stuck load cell, an overshooting tension loop) "
                  "stops the run safely."));
  KeySpec overruns =
      positive("safety.max_consecutive_overruns", ValueKind::integer, "", "3",
               "A controller update past safety.controller_deadline_s holds the previous command "
               "for one period; more than this many in a row stop the run safely.");
  k.push_back(atLeast(overruns, 1));
  KeySpec lifetime =
      key("safety.command_lifetime_periods", ValueKind::number, "", "2",
          "Each command is valid this many loop periods past the measurement it answers; a driver "
          "(and the bench's firmware) stops on its own when no newer one came by then.");
  lifetime.maximum = 100;
  k.push_back(atLeast(lifetime, 1));
}

// realtime: pacing the loop by the wall clock, and the scheduling it runs with.
void addRealtimeKeys(std::vector<KeySpec>& k) {
  k.push_back(choice("realtime.pacing", {"auto", "wall_clock"}, "auto",
                     "auto: hardware drivers pace the loop on the device's clock (their advance() waits), "
                     "simulators run as fast as they can; wall_clock: the host also sleeps until t0 + k Ts "
                     "(absolute deadlines), so a simulated plant runs in real time."));
  KeySpec priority =
      nonNegative("realtime.sched_fifo_priority", ValueKind::integer, "", "0",
                  "Run the loop under SCHED_FIFO at this priority (1-99; 0: leave the scheduler "
                  "alone). A refusal is reported in summary.json, not fatal.");
  priority.maximum = 99;
  k.push_back(priority);
  k.push_back(
      key("realtime.lock_memory", ValueKind::boolean, "", "false",
          "mlockall the process before the run (no page faults in the loop); a refusal is reported."));
}

// emulator: read only by `stylet emulate`, which stands in for the bench this scenario drives.
void addEmulatorKeys(std::vector<KeySpec>& k) {
  const std::string e = "emulator.";
  k.push_back(
      key(e + "plant_scenario", ValueKind::file, "", "",
          "A scenario whose plant (any simulated driver that takes tensions) stands behind the emulated "
          "bench; `stylet emulate` needs it."));
  k.push_back(positive(e + "device.max_tension_N", ValueKind::number, "N", "10",
                       "The device's tension limit, reported in the handshake."));
  k.push_back(positive(e + "device.max_speed_mm_per_s", ValueKind::number, "mm/s", "20",
                       "The device's fastest insertion speed."));
  k.push_back(key(e + "device.min_speed_mm_per_s", ValueKind::number, "mm/s", "-5",
                  "The device's fastest retraction (negative)."));
  k.push_back(positive(e + "device.max_depth_mm", ValueKind::number, "mm", "280", "The stage's travel."));
  KeySpec watchdog =
      positive(e + "device.watchdog_ms", ValueKind::integer, "ms", "100",
               "No frame from the host this long: tensions released, stage stopped, fault latched.");
  watchdog.maximum = 60000;
  k.push_back(watchdog);
  KeySpec period = positive(e + "device.state_period_ms", ValueKind::integer, "ms", "5",
                            "STATE every this long; also the emulated plant's step.");
  period.maximum = 1000;
  k.push_back(period);
  const ActuatorDynamics d;
  const auto y = [](double value) { return sdk::yamlNumber(value); };
  k.push_back(positive(e + "actuators.tension_bandwidth_hz", ValueKind::number, "Hz",
                       y(d.tension_bandwidth_hz),
                       "Bandwidth of each tendon's closed tension loop (first order)."));
  k.push_back(positive(e + "actuators.tension_rate_limit_N_per_s", ValueKind::number, "N/s",
                       y(d.tension_rate_limit_N_per_s), "Fastest change of a tendon's tension."));
  k.push_back(nonNegative(e + "actuators.load_cell_noise_N", ValueKind::number, "N", y(d.load_cell_noise_N),
                          "Standard deviation of each load cell's reading."));
  k.push_back(nonNegative(e + "actuators.load_cell_resolution_N", ValueKind::number, "N",
                          y(d.load_cell_resolution_N), "One load-cell count (0: none)."));
  k.push_back(positive(e + "actuators.max_speed_mm_per_s", ValueKind::number, "mm/s", y(d.max_speed_mm_per_s),
                       "The stage motor's speed limit."));
  k.push_back(nonNegative(e + "actuators.encoder_resolution_mm", ValueKind::number, "mm",
                          y(d.encoder_resolution_mm),
                          "One encoder count; the encoder sits on the motor, before the lead screw."));
  k.push_back(nonNegative(e + "actuators.backlash_mm", ValueKind::number, "mm", y(d.backlash_mm),
                          "The lead screw's dead band between motor and stage."));
  k.push_back(positive(e + "actuators.stall_detect_s", ValueKind::number, "s", y(d.stall_detect_s),
                       "A motor commanded to move that does not, this long, is a stall (fault latched)."));
  k.push_back(nonNegative(e + "tracker.rate_hz", ValueKind::number, "Hz", y(d.tip_rate_hz),
                          "The bench tracker's frame rate (0: the device reports no tip)."));
  k.push_back(nonNegative(e + "tracker.latency_s", ValueKind::number, "s", y(d.tip_latency_s),
                          "From a frame's acquisition to its tip in STATE."));
  k.push_back(nonNegative(e + "tracker.noise_mm", ValueKind::number, "mm", y(d.tip_noise_mm),
                          "Standard deviation of the reported tip, per axis."));
  k.push_back(nonNegative(e + "tracker.direction_noise_rad", ValueKind::number, "rad",
                          y(d.tip_direction_noise_rad),
                          "Standard deviation of the reported direction, per axis."));
  KeySpec fifo =
      nonNegative(e + "sched_fifo_priority", ValueKind::integer, "", "0",
                  "Run the emulated firmware's loop under SCHED_FIFO at this priority (0: no); its plant "
                  "thread stays a normal, lower-priority one. A refusal is reported.");
  fifo.maximum = 99;
  k.push_back(fifo);
  KeySpec seed = key(e + "seed", ValueKind::integer, "", "1",
                     "Seed of the noise, the link corruption and random fault times.");
  k.push_back(atLeast(seed, 0));
  k.push_back(
      key(e + "faults", ValueKind::text, "", "",
          "Faults to inject, comma-separated: KIND@TIME[+DURATION][:VALUE], TIME in s after the host's "
          "first ENABLE or \"random\"; KIND one of " +
              faultKindList() + " (docs/bench.md)."));
}

void addOutputAndPaperKeys(std::vector<KeySpec>& k) {
  k.push_back(
      key("outputs.plots", ValueKind::boolean, "", "true", "Write PNG plots (gnuplot) beside the log."));
  k.push_back(
      key("outputs.video", ValueKind::boolean, "", "false",
          "Record the plant's whole shape every step (shapes.csv, about 30 KB a step for the multibody "
          "plant) and write video.mp4 through the bench's top camera at the end; `stylet video` makes "
          "others from the same run."));
  k.push_back(
      nonNegative("outputs.shape_every_steps", ValueKind::integer, "", "10",
                  "centerline.csv gets the plant's whole centerline every this many steps and at the end "
                  "(0: only at the end); twist.csv gets the articulated twist every step."));
  KeySpec points = positive("outputs.max_shape_points", ValueKind::integer, "", "50000",
                            "Bound on the centerline points written to centerline.csv over a run (about 60 "
                            "bytes each: 3 MB by default); past it only the final shape is written, and "
                            "summary.json says so.");
  points.maximum = 1e8;
  k.push_back(points);

  KeySpec pf = key("paper.final_error_mm", ValueKind::number, "mm", "",
                   "The paper's published final error, for display.");
  k.push_back(atLeast(pf, 0.0));
  KeySpec pm =
      key("paper.max_error_mm", ValueKind::number, "mm", "", "The paper's published max error, for display.");
  k.push_back(atLeast(pm, 0.0));
  k.push_back(key("paper.figure", ValueKind::text, "", "", "Where the paper shows it, e.g. \"Fig. 7(a)\"."));
}

// Every number gets a physically meaningful range from its unit, and every integer one that fits its type,
// unless the key sets its own (scenarios/README.md, "Ranges").
void applyPhysicalRanges(std::vector<KeySpec>& keys) {
  struct Range {
    const char* unit;
    double limit;
  };
  constexpr Range ranges[] = {{"mm", 1e5},  {"mm/s", 1e3}, {"s", 1e7},          {"N", 1e3},
                              {"rad", 1e3}, {"", 1e9},     {"s, mm/s, N", 1e7}, {"1/(mm N)", 1.0}};
  for (KeySpec& spec : keys) {
    if (spec.kind == ValueKind::integer) {
      spec.maximum = std::min(spec.maximum, 1e8);
      spec.minimum = std::max(spec.minimum, -1e8);
      continue;
    }
    if (spec.kind == ValueKind::text || spec.kind == ValueKind::choice || spec.kind == ValueKind::file ||
        spec.kind == ValueKind::boolean)
      continue;
    for (const Range& r : ranges) {
      if (spec.unit != r.unit) continue;
      if (!spec.allow_infinity) spec.maximum = std::min(spec.maximum, r.limit);
      spec.minimum = std::max(spec.minimum, -r.limit);
    }
  }
}

}  // namespace

std::vector<KeySpec> hostScenarioKeys() {
  std::vector<KeySpec> k = topLevelKeys();
  const std::size_t closed_loop_first = k.size();
  addReferenceKeys(k);
  addSensorKeys(k);
  for (std::size_t i = closed_loop_first; i < k.size(); ++i) {
    if (k[i].only_when_key.empty()) k[i] = when(k[i], "mode", {"closed_loop"});
  }
  addSafetyKeys(k);
  addRealtimeKeys(k);
  addEmulatorKeys(k);
  addOpenLoopAndCalibration(k);
  addOutputAndPaperKeys(k);
  applyPhysicalRanges(k);
  return k;
}

}  // namespace stylet
