# Tension-aware variant. Paper Sec. IV-B(a): a 3-D path with sinusoidal segments. After a 40 mm straight run the path waves in x
# (amplitude 2 mm, wavelength 240 mm) and y (0.8 mm, 160 mm) while advancing 20 mm/s along z. Its curvature
# stays below 1.9e-3 1/mm, inside what three 7 N tendons can produce (2.24e-3 1/mm in the worst direction).
name: tension_tracking_sinusoid
description: Sinusoidal 3-D path, preview reference, tension-aware MPC (tau <= 7 N)
sample_time_s: 0.05
steps: 210
plant:
  discretization: euler_normalized
  input: tensions
controller:
  input_space: tensions
  horizon: 5
  reference_mode: preview
  position_weight: [100, 100, 100]
  # The paper's geometric model has no tendon drive: as compared with the paper since 0.9, without the change
  # penalty and rate limit the plugin defaults to for plants with one (docs/tension_aware_mpc.md).
  tension_change_weight: 0
  max_tension_rate_N_per_s: .inf
reference:
  type: sinusoid
  axial_speed_mm_per_s: 20
  amplitude_mm: [2.0, 0.8]
  wavelength_mm: [240, 160]
  straight_depth_mm: 40
paper:
  max_error_mm: 3.122
  figure: Fig. 7(a)
