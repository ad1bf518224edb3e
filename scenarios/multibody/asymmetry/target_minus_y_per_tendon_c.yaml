# Directional discrepancy: the asymmetric stylet (tendon 1 channel at 0.40 mm, tendons 2-3 at 0.6 mm) steered
# to the arc target at y = -25 mm with the per-tendon calibration of this stylet (stylet calibrate calibration_asymmetric.yaml).
description: Asymmetric stylet, target y = -25 mm, per_tendon c
sample_time_s: 0.05
duration_s: 14
plant:
  driver: multibody
  stylet:
    tendon_radius_mm: [0.40, 0.6, 0.6]
controller:
  input_space: virtual
  horizon: 5
  position_weight: [100, 100, 200]
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: per_tendon_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: arc
  speed_mm_per_s: 20
  target_mm: [0, -25, 180]
