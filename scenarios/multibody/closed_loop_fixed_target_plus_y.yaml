# Closed loop on the multibody plant, as the paper's bench experiments: a fixed planar target that bends toward tendon 1 alone (+y).
# Insertion speed <= 20 mm/s, tensions saturated at 7 N, ideal tip measurement. The tension-aware MPC (inputs
# u_s and the three tensions, their 0..7 N bounds in the optimisation) with the calibrated c
# (calibrated/default_calibration.yaml) and a 20-step (1 s, ~20 mm) horizon.
description: Fixed target at y = 25 mm, z = 180 mm on the multibody plant, tension-aware MPC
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
    calibration_file: calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: fixed
  target_mm: [0, 25, 180]
