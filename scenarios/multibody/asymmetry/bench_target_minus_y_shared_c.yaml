# Directional discrepancy under the paper's bench conditions (Sec. V-C): the virtual-input MPC with the
# paper's N = 5, Q, R, a 1 s sampling time (image-based tip tracking), 20 mm/s and the 7 N saturation block.
# The stylet's tendon 1 channel sits at 0.40 mm instead of 0.6 mm. Target away from tendon 1 (-y, tendons 2 and 3), with one shared c (the symmetric stylet's calibration).
description: Asymmetric stylet, bench settings (Ts 1 s), target y = -20 mm at z = 120 mm, shared c
sample_time_s: 1.0
duration_s: 12
plant:
  driver: multibody
  stylet:
    tendon_radius_mm: [0.40, 0.6, 0.6]
controller:
  input_space: virtual
  horizon: 5
  position_weight: [100, 100, 200]
  virtual_input_weight: [1, 1, 1]
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: ../calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: fixed
  target_mm: [0, -20, 120]
