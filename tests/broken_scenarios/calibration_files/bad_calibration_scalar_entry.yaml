format: stylet-calibration/1
tendons:
  - curvature_per_tension_per_mm_N: 3.7e-4
  - 3.7e-4
  - curvature_per_tension_per_mm_N: 3.7e-4
