# Directional discrepancy in open loop: the asymmetric stylet (tendon 1 channel at 0.40 mm) against the
# geometric model with per_tendon c; 5 N on tendons 2 and 3 (-y).
description: Asymmetric stylet, 5 N on tendons 2 and 3 (-y), geometric model with per_tendon c
mode: open_loop
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
  stylet:
    tendon_radius_mm: [0.40, 0.6, 0.6]
open_loop:
  profile:
    - [0, 20, 0, 5, 5]
compare:
  mapping:
    calibration_file: per_tendon_calibration.yaml
