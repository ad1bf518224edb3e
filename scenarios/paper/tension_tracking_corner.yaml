# Tension-aware variant. Paper Sec. IV-B(c): a path with a sharp corner. Straight along z for 100 mm, then an 8 degree corner toward
# +x and -y, then straight for another 120 mm (past the end of the run), travelled at 20 mm/s.
name: tension_tracking_corner
description: Polyline with a sharp 8 degree corner, preview reference, tension-aware MPC (tau <= 7 N)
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
  type: polyline
  speed_mm_per_s: 20
  waypoints_mm:
    - [0, 0, 0]
    - [0, 0, 100]
    - [14.46, -8.35, 218.83]
paper:
  max_error_mm: 1.0
  figure: Fig. 7(c)
