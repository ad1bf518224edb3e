# Paper Sec. IV-B(b): a circular helix of radius 2.5 mm and pitch 250 mm travelled at 20 mm/s.
# Its axis is tilted by atan(2 pi r / pitch) = 3.6 degrees from z so that it starts at the origin tangent to z
# with its constant curvature 1.57e-3 1/mm (70 % of the tendons' worst-direction limit) from the first step.
name: tracking_helix
description: Helix, preview reference, paper weights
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
paper:
  max_error_mm: 3.4
  figure: Fig. 7(b)
