# The paper's bench experiment end to end in software (Sec. V-C): the multibody plant, the downward webcam
# rendered every frame (30 frames/s, one frame of latency, pixel noise), the tip tracker, the tension-aware MPC.
# A fixed planar target away from tendon 1 (-y, tendons 2 and 3); the tracker locates the tip on the motion plane
# x = 0 with the camera calibrated from rendered checkerboards (calibrated/bench_cameras.yaml, made by
# `stylet camera-calibrate --out scenarios/camera/calibrated/bench_cameras.yaml`).
description: Fixed target at y = -25 mm, z = 180 mm on the multibody plant through the camera and the tracker
sample_time_s: 0.05
duration_s: 14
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
  type: fixed
  target_mm: [0, -25, 180]
sensor:
  type: camera
  views: 1
  camera_file: calibrated/bench_cameras.yaml
  frame_rate_hz: 30
  latency_frames: 1
# What the controller is given: the tip estimated from the model and the commands, each camera reading
# taken at the time its frame was exposed (docs/sensing.md).
estimator:
  type: model
