# Paper Sec. IV-A, target 1: the bilinear MPC over virtual inputs on the geometric model.
name: fixed_target_1
description: Fixed target 1 of the paper, Ts 0.05 s, N 5, 210 steps, Q diag(100,100,200), R diag(1,1,1)
sample_time_s: 0.05
steps: 210
plant:
  driver: geometric
  discretization: euler_normalized
  input: virtual
  initial_position_mm: [0, 0, 0]
  initial_direction: [0, 0, 1]
controller:
  plugin: bilinear_mpc
  input_space: virtual
  horizon: 5
  prediction_model: euler_normalized
  position_weight: [100, 100, 200]
  virtual_input_weight: [1, 1, 1]
  min_insertion_speed_mm_per_s: -1
  max_insertion_speed_mm_per_s: 24
  max_bend_rate_rad_per_s: 5
reference:
  type: fixed
  target_mm: [5, -15, 150]
paper:
  final_error_mm: 0.144
  figure: Fig. 6
