# An open-loop profile through the bench driver that waits a second before inserting (for the test that
# profiles play on the run's clock, not on the device's, which counts from when it powered up).
description: Open-loop profile on the bench that waits 1 s, then inserts at 20 mm/s
mode: open_loop
sample_time_s: 0.05
duration_s: 1.5
plant:
  driver: bench
  connection: serial
  baud_rate: 115200
open_loop:
  profile:
    - [0, 0, 0, 0, 0]
    - [1, 20, 0, 0, 0]
compare:
  mapping:
    calibration_file: ../../scenarios/multibody/calibrated/default_calibration.yaml
outputs:
  plots: false
