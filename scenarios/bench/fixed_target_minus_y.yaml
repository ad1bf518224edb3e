# The paper's bench experiment with a fixed planar target that bends away from tendon 1 (-y, tendons 2 and 3), driven through the bench
# driver at 20 Hz: the same controller plugin and settings as scenarios/multibody/closed_loop_fixed_target_minus_y.yaml.
# Run against the emulator (docs/bench.md):
#   stylet emulate scenarios/bench/fixed_target_minus_y.yaml --pty          # prints "device: /dev/pts/N"
#   stylet run scenarios/bench/fixed_target_minus_y.yaml --set plant.device=/dev/pts/N
# or scripts/run_on_emulator.sh scenarios/bench/fixed_target_minus_y.yaml. On the real bench, the port instead.
description: Fixed target at y = -25 mm, z = 180 mm through the bench driver, tension-aware MPC
sample_time_s: 0.05
duration_s: 14
plant:
  driver: bench
  connection: serial
  baud_rate: 115200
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
  plant_scenario: ../multibody/closed_loop_fixed_target_minus_y.yaml
reference:
  type: fixed
  target_mm: [0, -25, 180]
# What the controller is given: the bench tracker's tip filtered through the model and the commands applied
# (docs/sensing.md); 0.02 mm per axis is the emulated tracker's noise.
estimator:
  type: model
  position_noise_mm: 0.02
