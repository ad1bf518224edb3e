# Open loop: 6 N on tendon 1 for the first 100 mm, then a step to 6 N on tendon 2 (an S-like 3D path).
description: A step from one tendon to another (tendon 1 then tendon 2, 6 N)
mode: open_loop
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
open_loop:
  profile:
    - [0, 20, 6, 0, 0]
    - [5, 20, 0, 6, 0]
compare:
  mapping:
    calibration_file: calibrated/default_calibration.yaml
