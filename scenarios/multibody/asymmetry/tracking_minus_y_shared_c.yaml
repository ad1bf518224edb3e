# Directional discrepancy where the controller's predictions use c: the tension-aware MPC (its model maps
# tensions to curvature with the calibration) at the bench's 1 s sampling (20 mm per step), exact zero-order-hold
# prediction, tracking the planar arc to a target within the weak tendon's 7 N reach (75 % of it toward +y).
# The stylet's tendon 1 channel sits at 0.40 mm instead of 0.6 mm (c_1 one third lower).
# Steered away from tendon 1 (-y: tendons 2 and 3 together), with one shared c (the symmetric stylet's calibration, as if the asymmetry were unknown).
# scenarios/studies/asymmetry.yaml runs this over 20 mirrored target pairs.
description: Asymmetric stylet, tension-aware MPC at Ts 1 s, arc to y = -10 mm at z = 120 mm, shared c
sample_time_s: 1.0
duration_s: 12
plant:
  driver: multibody
  stylet:
    tendon_radius_mm: [0.40, 0.6, 0.6]
controller:
  input_space: tensions
  horizon: 5
  prediction_model: exact
  position_weight: [100, 100, 100]
  # The asymmetry study's 5-stage runs, as measured before 0.13.0's tension-space defaults (the rate-aware
  # ones are tuned for 20 stages: at 5 the change penalty outweighs the short horizon's lateral reach; and
  # LD_LBFGS, converging further, ends the shared-c +y run closer than LD_MMA did: docs/tension_aware_mpc.md).
  tension_change_weight: 0
  max_tension_rate_N_per_s: .inf
  solver:
    algorithm: LD_MMA
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: ../calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
reference:
  type: arc
  speed_mm_per_s: 20
  target_mm: [0, -10, 120]
