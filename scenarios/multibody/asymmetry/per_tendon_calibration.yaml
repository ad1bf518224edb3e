# written by stylet calibrate from libstylet_driver_multibody.so (scenario scenarios/multibody/asymmetry/calibration_asymmetric.yaml)
format: stylet-calibration/1
tendons:
  - curvature_per_tension_per_mm_N: 0.00026128249  # R^2 0.99996554, linear up to 7 N
  - curvature_per_tension_per_mm_N: 0.00039187844  # R^2 0.99996681, linear up to 7 N
  - curvature_per_tension_per_mm_N: 0.00039187844  # R^2 0.99996681, linear up to 7 N
