# The 7 N path of tendon 1 over the tissue's Young's modulus, from a soft, prostate-like tissue to the paper's
# phantom: how far the multibody stylet's path is from the paper's one constant curvature. Each run inserts
# 150 mm at 20 mm/s with 7 N on tendon 1 (the calibration's top level, as tissue_calibration.yaml measures it
# from the calibration's paths), and the study host computes the path metrics from each run's log.csv.
#   stylet study run scenarios/studies/tissue_paths.yaml && stylet study report results/studies/tissue_paths
format: stylet-study/1
scenarios: [../multibody/default_insertion.yaml]
set: {duration_s: 7.5, open_loop.profile: [[0, 20, 7, 0, 0]]}
factors:
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.02, 0.05, 0.1, 0.19]}
metrics:
  - tip_path.curvature_ratio_halves
  - tip_path.circle_rms_mm
  - tip_path.circle_curvature_per_mm
  - tip_path.first_half_curvature_per_mm
  - tip_path.second_half_curvature_per_mm
