# The helix of tracking_helix.yaml, but the reference stops abruptly at 10 s while the run goes on to 10.5 s,
# as in the paper (Sec. IV-B(b), 3.4 mm at the terminal point). With preview the MPC sees the stop coming.
name: tracking_helix_abrupt_stop
description: Helix whose reference stops abruptly at 10 s (the paper's terminal transient)
sample_time_s: 0.05
steps: 210
plant:
  discretization: euler_normalized
  input: virtual
controller:
  input_space: virtual
  horizon: 5
  reference_mode: preview
  position_weight: [100, 100, 200]
  virtual_input_weight: [1, 1, 1]
reference:
  type: helix
  speed_mm_per_s: 20
  radius_mm: 2.5
  pitch_mm: 250
  end_time_s: 10
paper:
  max_error_mm: 3.4
  figure: Fig. 7(b)
