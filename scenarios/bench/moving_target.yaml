# The paper's bench experiment with a moving target (the helix of radius 2.5 mm, pitch 250 mm, at 20 mm/s),
# driven through the bench driver at 20 Hz: the same controller plugin and settings as
# scenarios/multibody/closed_loop_moving_target.yaml. Run against the emulator as docs/bench.md shows:
#   scripts/run_on_emulator.sh scenarios/bench/moving_target.yaml
description: Moving target (helix at 20 mm/s) through the bench driver
sample_time_s: 0.05
duration_s: 10
plant:
  driver: bench
  connection: serial
controller:
  input_space: tensions
  horizon: 20
  position_weight: [100, 100, 100]
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: ../multibody/calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
  workspace_min_mm: [-40, -40, -5]
  workspace_max_mm: [40, 40, 250]
  max_depth_mm: 250
emulator:
  plant_scenario: ../multibody/closed_loop_moving_target.yaml
reference:
  type: helix
  speed_mm_per_s: 20
  radius_mm: 2.5
  pitch_mm: 250
# What the controller is given: the bench tracker's tip filtered through the model and the commands applied
# (docs/sensing.md); 0.02 mm per axis is the emulated tracker's noise.
estimator:
  type: model
  position_noise_mm: 0.02
