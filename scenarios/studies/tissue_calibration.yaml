# The multibody stylet calibrated at each Young's modulus of the tissue, from a soft, prostate-like tissue to
# the paper's phantom: `stylet calibrate` on 1-7 N (kappa = c tau fitted per tendon), tendon 1's fit and the
# shape of its 7 N path (the constant-curvature circle's residual, the curvature of the second half of the
# 150 mm over the first's: 1 is the paper's constant curvature). The tissue study (tissue.yaml) uses these
# calibrations in its closed loops.
#   stylet study run scenarios/studies/tissue_calibration.yaml
format: stylet-study/1
scenarios: [../multibody/calibration.yaml]
set: {calibration.tension_levels_N: [1, 2, 3, 4, 5, 6, 7]}
factors:
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.02, 0.05, 0.1, 0.19]}
metrics:
  - tendon_1.curvature_per_tension_per_mm_N
  - tendon_1.r_squared
  - tendon_1.linear_up_to_N
  - tendon_1.top_level.curvature_ratio_halves
  - tendon_1.top_level.circle_rms_mm
