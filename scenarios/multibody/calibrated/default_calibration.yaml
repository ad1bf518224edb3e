# written by stylet calibrate from libstylet_driver_multibody.so (scenario scenarios/multibody/calibration.yaml)
format: stylet-calibration/1
tendons:
  - curvature_per_tension_per_mm_N: 0.00037526053  # R^2 0.99996951, linear up to 30 N
  - curvature_per_tension_per_mm_N: 0.00037525578  # R^2 0.99996964, linear up to 30 N
  - curvature_per_tension_per_mm_N: 0.00037525578  # R^2 0.99996964, linear up to 30 N
