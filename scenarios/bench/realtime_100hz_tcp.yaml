# The real-time loop at 100 Hz over loopback TCP: the moving target through the bench driver, the
# emulator backed by the multibody plant, the host's loop and the emulated firmware under SCHED_FIFO (when
# permitted; summary.json and the emulator's log say when refused) and commands valid for 5 periods (50 ms).
# summary.json's realtime.loop_jitter_ms is the figure the README quotes.
# Run: scripts/run_on_emulator.sh scenarios/bench/realtime_100hz_tcp.yaml
description: Moving target at 100 Hz over loopback TCP (real-time loop jitter)
sample_time_s: 0.01
duration_s: 10
plant:
  driver: bench
  connection: tcp
  host: 127.0.0.1
  port: 5760
  heartbeat_period_s: 0.02
controller:
  input_space: virtual
  horizon: 5
  sample_time_s: 0.05
  position_weight: [100, 100, 200]
  max_insertion_speed_mm_per_s: 20
  mapping:
    calibration_file: ../multibody/calibrated/default_calibration.yaml
safety:
  max_tension_N: 7
  max_insertion_speed_mm_per_s: 20
  workspace_min_mm: [-40, -40, -5]
  workspace_max_mm: [40, 40, 250]
  max_depth_mm: 250
  command_lifetime_periods: 5
realtime:
  sched_fifo_priority: 50
  lock_memory: true
emulator:
  sched_fifo_priority: 60
  plant_scenario: ../multibody/closed_loop_moving_target.yaml
  device:
    state_period_ms: 5
reference:
  type: helix
  speed_mm_per_s: 20
  radius_mm: 2.5
  pitch_mm: 250
