# Closed loop on the multibody plant: a moving target along the paper's helix (radius 2.5 mm, pitch 250 mm,
# 20 mm/s), 200 mm of insertion; tensions saturated at 7 N, ideal tip measurement, calibrated mapping. The
# tension-aware MPC with a 20-step (1 s) horizon, as the fixed targets: its tensions change by at most 1 N a step
# (the plugin's default rate limit), where the virtual-input MPC's mapped tensions switch between 0 and 7 N.
description: Moving target (helix at 20 mm/s) on the multibody plant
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
    calibration_file: calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: helix
  speed_mm_per_s: 20
  radius_mm: 2.5
  pitch_mm: 250
