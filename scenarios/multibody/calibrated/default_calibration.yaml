# written by stylet calibrate from libstylet_driver_multibody.so (scenario scenarios/multibody/calibration.yaml)
format: stylet-calibration/1
tendons:
  - curvature_per_tension_per_mm_N: 0.00039049825  # R^2 0.99996634, linear up to 30 N
  - curvature_per_tension_per_mm_N: 0.00039049324  # R^2 0.99996649, linear up to 30 N
  - curvature_per_tension_per_mm_N: 0.00039049324  # R^2 0.99996649, linear up to 30 N
