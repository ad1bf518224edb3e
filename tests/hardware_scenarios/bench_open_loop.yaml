# An open-loop profile through the bench driver (for the tests of `stylet compare` on hardware): 3 N on
# tendon 1 at 20 mm/s, in a workspace that ends at z = 30 mm, so the host must stop it there.
description: Open-loop profile on the bench, leaving a short workspace
mode: open_loop
sample_time_s: 0.05
duration_s: 4
plant:
  driver: bench
  connection: serial
  baud_rate: 115200
open_loop:
  profile:
    - [0, 20, 3, 0, 0]
compare:
  mapping:
    calibration_file: ../../scenarios/multibody/calibrated/default_calibration.yaml
safety:
  workspace_min_mm: [-40, -40, -5]
  workspace_max_mm: [40, 40, 30]
outputs:
  plots: false
