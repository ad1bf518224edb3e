# expect: open_loop.profile: expected a list of [time_s, speed_mm_per_s, tau1_N, tau2_N, tau3_N] rows (s, mm/s, N), got a list of 1
mode: open_loop
plant: {driver: multibody}
open_loop:
  profile:
    - [0, 20, 1, 0]
