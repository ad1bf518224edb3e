# written by stylet calibrate from libstylet_driver_multibody.so (scenario scenarios/multibody/calibration.yaml)
format: stylet-calibration/1
tendons:
  - curvature_per_tension_per_mm_N: 0.00039188332  # R^2 0.99996667, linear up to 30 N
  - curvature_per_tension_per_mm_N: 0.00039187844  # R^2 0.99996681, linear up to 30 N
  - curvature_per_tension_per_mm_N: 0.00039187844  # R^2 0.99996681, linear up to 30 N
