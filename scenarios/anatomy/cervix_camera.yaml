# cervix_multibody.yaml with the camera in the loop: the tip the controller sees is triangulated from the
# rendered top and side views of the bench (30 frames/s, one frame of latency), as
# ../camera/closed_loop_moving_target.yaml. Stylised anatomy, not patient data (cervix_geometric.yaml).
description: Cervix case (stylised), multibody plant seen through two cameras, tension-aware MPC keeping its distance from four organs
sample_time_s: 0.05
duration_s: 20
plant:
  driver: multibody
controller:
  input_space: tensions
  horizon: 20
  position_weight: [100, 100, 100]
  # A planned path bends all the way: at the plugin's 20 1/N^2 the run lags it by 2.6 mm at the end, at 1 it
  # follows to 0.011 mm without a tension jump (docs/anatomy.md, "Controller settings").
  tension_change_weight: 1
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: ../multibody/calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: anatomy_target
sensor:
  type: camera
  views: 2
  camera_file: ../camera/calibrated/bench_cameras.yaml
  frame_rate_hz: 30
  latency_frames: 1
# The controller is given the tip estimator's output: the camera's readings filtered through the model and
# the commands applied, their latency taken out (docs/sensing.md), as in ../camera/closed_loop_moving_target.yaml.
estimator:
  type: model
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
