# Tension-aware variant of paper target 1: the MPC decides (u_s, tau_1..3) with 0 <= tau <= 7 N, and the
# plant bends by its own forward mapping of those tensions. Q is isotropic: the paper's diag(100,100,200)
# makes this controller under-steer (final errors of 2-9 mm), see docs/tension_aware_mpc.md.
name: tension_fixed_target_1
description: Target 1 of the paper with the tension-aware MPC, Q diag(100,100,100)
sample_time_s: 0.05
steps: 210
plant:
  driver: geometric
  discretization: euler_normalized
  input: tensions
controller:
  plugin: bilinear_mpc
  input_space: tensions
  horizon: 5
  prediction_model: euler_normalized
  position_weight: [100, 100, 100]
  tension_space_speed_weight: 1
  tension_space_tension_weight: 1e-3
  # The paper's geometric model has no tendon drive: as compared with the paper since 0.9, without the change
  # penalty and rate limit the plugin defaults to for plants with one (docs/tension_aware_mpc.md).
  tension_change_weight: 0
  max_tension_rate_N_per_s: .inf
  min_insertion_speed_mm_per_s: -1
  max_insertion_speed_mm_per_s: 24
reference:
  type: fixed
  target_mm: [5, -15, 150]
paper:
  final_error_mm: 0.144
  figure: Fig. 6 (virtual inputs)
