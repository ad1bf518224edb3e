# Directional asymmetry: the tension-aware MPC at the bench's 1 s sampling on the asymmetric stylet (tendon 1
# weaker) tracking the arc to mirrored planar targets, toward tendon 1 (side 1: +y, the weak tendon alone)
# and away from it (side -1: -y, tendons 2 and 3), with one shared c and with the per-tendon calibration.
# Target (0, side y, z): the single arc from the start that needs the fraction reach_fraction of the weak
# tendon's 7 N reach, 7 c_1, at depth z: y = (1 - sqrt(1 - k^2 z^2)) / k with k = reach_fraction 7 c_1 (c_1
# read from the per-tendon calibration file), y rounded to 0.001 mm. The report pairs each target with its
# mirror (paired: side): mean and max errors per side and calibration, and at how many pairs +y ends farther.
#   stylet study run scenarios/studies/asymmetry.yaml && stylet study report results/studies/asymmetry
format: stylet-study/1
scenarios: [../multibody/asymmetry/tracking_plus_y_shared_c.yaml]
variables:
  c_1: {file: ../multibody/asymmetry/per_tendon_calibration.yaml, key: tendons.0.curvature_per_tension_per_mm_N}
factors:
  # Paths relative to the scenario's folder, as the scenario's own.
  - key: controller.mapping.calibration_file
    values: [../calibrated/default_calibration.yaml, per_tendon_calibration.yaml]
  - {name: side, values: [1, -1]}
  - {name: depth_mm, values: [80, 100, 120, 140, 160]}
  - {name: reach_fraction, values: [0.3, 0.5, 0.7, 0.85]}
derived:
  reference.target_mm:
    - 0
    - side * round(1000 * (1 - sqrt(1 - (reach_fraction * 7 * c_1 * depth_mm)^2)) / (reach_fraction * 7 * c_1)) / 1000
    - depth_mm
paired: side
metrics: [final_error_mm, rms_error_mm, max_error_mm, max_tension_N]
