# Monte-Carlo robustness of the multibody closed loop (the helix moving target): how often does the MPC,
# calibrated on the paper's phantom (E = 0.19 N/mm^2, the default calibration), still reach the target within
# 1 mm when the tissue, the tendons and the sensing differ from what it was calibrated for?
#   stylet study run scenarios/studies/robustness.yaml -j 2
format: stylet-study/1
name: robustness
scenarios: [../multibody/closed_loop_moving_target.yaml]
set:
  sensor.type: gaussian
seed: 2026
factors:
  # Tissue from half as stiff to 1.6 times as stiff as the calibrated phantom.
  - key: plant.tissue.young_modulus_N_mm2
    distribution: log_uniform
    low: 0.095
    high: 0.3
  # Tendon channel radius (the moment arm: curvature per newton scales with it), +-0.1 mm about 0.6 mm.
  - key: plant.stylet.tendon_radius_mm
    distribution: truncated_normal
    mean: 0.6
    standard_deviation: 0.05
    low: 0.5
    high: 0.7
  # Where the tendons really lie about the axis, against the angle the controller's mapping assumes.
  - key: plant.stylet.tendon_angle_offset_rad
    distribution: normal
    mean: 0
    standard_deviation: 0.05
  # Capstan friction of the tendons in their channels (calibrated without any).
  - key: plant.stylet.tendon_friction_coefficient
    distribution: uniform
    low: 0
    high: 0.1
  # Tip sensing noise per axis.
  - key: sensor.position_noise_std_mm
    distribution: uniform
    low: 0
    high: 0.3
  - key: sensor.direction_noise_std_rad
    distribution: uniform
    low: 0
    high: 0.02
sampling: {method: latin_hypercube, samples: 1000}
replicates: {count: 1, seed_keys: [sensor.seed]}
metrics: [final_error_mm, rms_error_mm, max_error_mm, max_tension_N, safety_clamped_steps]
success:
  final_error_mm: {at_most: 1.0}
  max_tension_N: {at_most: 7.0}
  state: {equals: finished}
run_timeout_s: 120
