# expect: open_loop.profile: missing; expected a list of [time_s, speed_mm_per_s, tau1_N, tau2_N, tau3_N] rows
mode: open_loop
plant: {driver: multibody}
