# Tension-aware variant. Paper Sec. IV-B(b): a circular helix of radius 2.5 mm and pitch 250 mm travelled at 20 mm/s.
# Its axis is tilted by atan(2 pi r / pitch) = 3.6 degrees from z so that it starts at the origin tangent to z
# with its constant curvature 1.57e-3 1/mm (70 % of the tendons' worst-direction limit) from the first step.
name: tension_tracking_helix
description: Helix, preview reference, tension-aware MPC (tau <= 7 N)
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
  type: helix
  speed_mm_per_s: 20
  radius_mm: 2.5
  pitch_mm: 250
paper:
  max_error_mm: 3.4
  figure: Fig. 7(b)
