# Directional discrepancy in open loop: the asymmetric stylet (tendon 1 channel at 0.40 mm) against the
# geometric model with per_tendon c; 5 N on tendon 1 (+y).
description: Asymmetric stylet, 5 N on tendon 1 (+y), geometric model with per_tendon c
mode: open_loop
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
  stylet:
    tendon_radius_mm: [0.40, 0.6, 0.6]
open_loop:
  profile:
    - [0, 20, 5, 0, 0]
compare:
  mapping:
    calibration_file: per_tendon_calibration.yaml
