# Closed loop on the multibody plant, virtual-input MPC (the paper's) steered along the constant-curvature
# arc to a planar target that bends toward tendon 1 alone (+y).
# Insertion speed <= 20 mm/s, tensions saturated at 7 N, ideal tip measurement; the controller maps virtual
# inputs to tensions with the calibrated c (calibrated/default_calibration.yaml, from stylet calibrate).
description: Fixed target at y = 25 mm, z = 180 mm on the multibody plant
sample_time_s: 0.05
duration_s: 14
plant:
  driver: multibody
controller:
  input_space: virtual
  horizon: 5
  position_weight: [100, 100, 200]
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: arc
  speed_mm_per_s: 20
  target_mm: [0, 25, 180]
