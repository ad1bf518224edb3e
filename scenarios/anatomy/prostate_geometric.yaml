# A prostate case, stylised (not patient data): a target lateral in the gland, 95 mm deep, whose straight
# approach runs under the pubic arch (a closed mesh, meshes/pubic_arch.obj) closer than its margin; the
# urethra beside it and the rectum behind. Patient frame: origin at the template's centre, z the insertion
# axis, y anterior. The tendons bend at most ~2.2e-3 1/mm, 1 mm of reach in the first 30 mm: the plan dips
# away from the arch first and turns to the target behind it. Plan with `--buffer 0.25` (the controller's own
# clearance_buffer_mm): scripts/anatomy_scene.sh scenarios/anatomy/prostate_geometric.yaml --buffer 0.25.
description: Prostate case (stylised), geometric plant, pubic arch as a mesh, tension-aware MPC keeping its distance
sample_time_s: 0.05
duration_s: 14
plant:
  driver: geometric
  input: tensions
controller:
  input_space: tensions
  horizon: 20
  position_weight: [100, 100, 100]
  tension_change_weight: 1  # as cervix_geometric.yaml: a planned path is followed closely at 1, lags at 20
  max_insertion_speed_mm_per_s: 20
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: anatomy_target
anatomy:
  needle_radius_mm: 0.65
  target_mm: [3, 0, 95]
  target_radius_mm: 2
  template: {rows: 1, columns: 3, spacing_mm: 5, hole: A2}
  organs:
    urethra: {shape: capsule, start_mm: [-5, -4, 0], end_mm: [-5, -3, 110], radius_mm: 2, margin_mm: 1.5}
    rectum: {shape: capsule, start_mm: [0, -26, 0], end_mm: [0, -26, 110], radius_mm: 10, margin_mm: 3}
    pubic_arch: {shape: mesh, file: meshes/pubic_arch.obj, translation_mm: [0, -17, 30], margin_mm: 0.5}
