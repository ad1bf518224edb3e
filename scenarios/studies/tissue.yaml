# Tissue as a parameter: the multibody closed loops (the helix and the fixed target (0, 25, 180) mm) over
# the tissue's Young's modulus E crossed with the calibration at each E (tissue_calibration.yaml, run first
# into uses/calibration/): the diagonal is a controller calibrated in its own tissue, the phantom's column
# (E = 0.19) one that does not know the tissue it is in. runs.csv holds the calibration file of each run
# (uses/calibration/runs/.../calibration.yaml; the calibration's own runs.csv says at which E).
#   stylet study run scenarios/studies/tissue.yaml && stylet study report results/studies/tissue
format: stylet-study/1
uses: {calibration: tissue_calibration.yaml}
scenarios: [../multibody/closed_loop_moving_target.yaml, ../multibody/closed_loop_fixed_target_plus_y.yaml]
factors:
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.02, 0.05, 0.1, 0.19]}
  - {key: controller.mapping.calibration_file, from: {study: calibration, file: calibration.yaml}}
