# The moving target (the paper's helix, radius 2.5 mm, pitch 250 mm, 20 mm/s) on the multibody plant, sensed in
# 3-D by two rendered cameras (the downward webcam and one from the side, 30 frames/s, one frame of latency),
# the tip triangulated with the cameras calibrated from rendered checkerboards. The tension-aware MPC, as
# ../multibody/closed_loop_moving_target.yaml.
description: Moving target (helix at 20 mm/s) on the multibody plant through two cameras
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
controller:
  input_space: tensions
  horizon: 20
  position_weight: [100, 100, 100]
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: ../multibody/calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: helix
  speed_mm_per_s: 20
  radius_mm: 2.5
  pitch_mm: 250
sensor:
  type: camera
  views: 2
  camera_file: calibrated/bench_cameras.yaml
  frame_rate_hz: 30
  latency_frames: 1
# What the controller is given: the tip estimated from the model and the commands, each camera reading
# taken at the time its frame was exposed (docs/sensing.md).
estimator:
  type: model
