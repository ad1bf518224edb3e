# A calibration on the bench driver (for the test that `stylet calibrate` refuses hardware without the flag).
description: Calibration insertions asked of the bench
mode: calibration
plant:
  driver: bench
  connection: serial
calibration:
  tension_levels_N: [1, 2]
