# written by stylet calibrate from libstylet_driver_multibody.so (scenario scenarios/multibody/asymmetry/calibration_asymmetric.yaml)
format: stylet-calibration/1
tendons:
  - curvature_per_tension_per_mm_N: 0.00026035935  # R^2 0.99996519, linear up to 7 N
  - curvature_per_tension_per_mm_N: 0.00039049324  # R^2 0.99996649, linear up to 7 N
  - curvature_per_tension_per_mm_N: 0.00039049324  # R^2 0.99996649, linear up to 7 N
