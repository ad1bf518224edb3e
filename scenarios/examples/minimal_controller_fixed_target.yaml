# The SDK example controller (examples/minimal_controller) steering the geometric model to the paper's target 1.
description: Example controller plugin on the geometric plant, target (5, -15, 150) mm
sample_time_s: 0.05
steps: 300
plant:
  driver: geometric
controller:
  plugin: minimal_controller
  insertion_speed_mm_per_s: 20
  steering_gain_per_s: 2
reference:
  type: fixed
  target_mm: [5, -15, 150]
