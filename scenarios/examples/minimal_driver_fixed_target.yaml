# The paper's MPC steering the SDK example driver (examples/minimal_driver), whose actuator delivers 80 % of
# the commanded bend rate, to the paper's target 1.
description: Bilinear MPC on the example driver plugin, target (5, -15, 150) mm
sample_time_s: 0.05
steps: 210
plant:
  driver: minimal_driver
  actuator_gain: 0.8
controller:
  plugin: bilinear_mpc
reference:
  type: fixed
  target_mm: [5, -15, 150]
