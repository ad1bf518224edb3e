# Open loop, as the paper's Sec. V-B: constant 5 N on tendon 1 over a 200 mm insertion at 20 mm/s.
description: Constant tension on one tendon (5 N on tendon 1)
mode: open_loop
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
open_loop:
  profile:
    - [0, 20, 5, 0, 0]
compare:
  mapping:
    calibration_file: calibrated/default_calibration.yaml
