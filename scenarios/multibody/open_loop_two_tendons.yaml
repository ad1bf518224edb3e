# Open loop: tendons 2 and 3 together (4 N and 2.5 N) bend between them, opposite to tendon 1.
description: Two tendons combined (4 N on tendon 2, 2.5 N on tendon 3)
mode: open_loop
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
open_loop:
  profile:
    - [0, 20, 0, 4, 2.5]
compare:
  mapping:
    calibration_file: calibrated/default_calibration.yaml
