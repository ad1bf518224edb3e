# What sets the direction the tip cuts in, calibrated: the cutting line (the tip cuts along its heading)
# against the tip force balance (the cut leaves the heading by lateral tip force / k_phi, k_phi = factor x E)
# over the off-axis stiffness factor, each at a soft, prostate-like tissue and at the paper's phantom:
# `stylet calibrate` on 1-7 N, tendon 1's c and its 7 N path's curvature growth (second half over first;
# 1 = constant curvature). The tip-model study (tip_model.yaml) runs the closed loops with these.
#   stylet study run scenarios/studies/tip_model_calibration.yaml
format: stylet-study/1
scenarios: [../multibody/calibration.yaml]
set: {calibration.tension_levels_N: [1, 2, 3, 4, 5, 6, 7]}
factors:
  # The factor does nothing under the cutting line: its level there is the default.
  - keys: [plant.tissue.tip_model, plant.tissue.tip_off_axis_stiffness_factor_mm2]
    values: [[cutting_line, 1.69], [force_balance, 1690], [force_balance, 169], [force_balance, 16.9],
             [force_balance, 1.69]]
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.02, 0.19]}
metrics:
  - tendon_1.curvature_per_tension_per_mm_N
  - tendon_1.r_squared
  - tendon_1.top_level.curvature_ratio_halves
  - tendon_1.top_level.circle_rms_mm
