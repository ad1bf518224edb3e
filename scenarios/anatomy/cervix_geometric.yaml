# The cervix case of the paper's Fig. 1, stylised (not patient data): a target in the distal uterine fundus
# behind the sigmoid colon and a loop of small bowel, the bladder in front and the rectum behind. Patient
# frame: origin at the template's centre, z the insertion axis (cranial), y anterior, x to the patient's
# left. `stylet plan` picks the hole and the path (scripts/anatomy_scene.sh runs the whole case); as it
# stands this file steers straight at the target from the hole the plan picks, B3 (docs/anatomy.md).
description: Cervix case (stylised), geometric plant, tension-aware MPC keeping its distance from four organs
sample_time_s: 0.05
duration_s: 20
plant:
  driver: geometric
  input: tensions
controller:
  input_space: tensions
  horizon: 20
  position_weight: [100, 100, 100]
  # A planned path bends all the way: at the plugin's 20 1/N^2 the run lags it by 2.6 mm at the end, at 1 it
  # follows to 0.011 mm without a tension jump (docs/anatomy.md, "Controller settings").
  tension_change_weight: 1
  max_insertion_speed_mm_per_s: 20
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: anatomy_target
anatomy:
  needle_radius_mm: 0.75
  target_mm: [6, 4, 150]
  target_radius_mm: 2.5
  template: {rows: 3, columns: 3, spacing_mm: 5, origin_mm: [-10, 0, 0], hole: B3}
  organs:
    bladder: {shape: ellipsoid, center_mm: [0, 34, 75], radii_mm: [30, 16, 26], margin_mm: 5}
    rectum: {shape: capsule, start_mm: [0, -30, 0], end_mm: [0, -30, 110], radius_mm: 11, margin_mm: 5}
    sigmoid: {shape: capsule, start_mm: [-10, -12, 100], end_mm: [-10, 12, 100], radius_mm: 4, margin_mm: 2}
    small_bowel: {shape: sphere, center_mm: [4, 1, 75], radius_mm: 3.5, margin_mm: 2}
