# The default multibody insertion: 200 mm at 20 mm/s (10 s) with tendon 1 at 3 N, open loop.
# Every stylet, tissue and solver parameter is at its documented default (scenarios/README.md).
description: 200 mm open-loop insertion at 20 mm/s, tendon 1 pulled with 3 N, into SimuGel
mode: open_loop
sample_time_s: 0.05
duration_s: 10
plant:
  driver: multibody
open_loop:
  profile:
    - [0, 20, 3, 0, 0]
