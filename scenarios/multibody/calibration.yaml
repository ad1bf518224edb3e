# Calibration of the default multibody stylet, as in the paper's Sec. II-C (Fig. 5b): planar insertions of
# 150 mm at 20 mm/s with 1..50 N on each tendon, curvature from a circle fit of the tip path sampled every 5 mm;
# c is fitted on 1-7 N (the bench's range); the higher levels show where kappa = c tau stops holding.
description: Per-tendon kappa = c tau of the default multibody stylet in SimuGel
mode: calibration
safety:
  max_tension_N: 50  # the levels beyond the bench's 7 N, on the simulated plant only
plant:
  driver: multibody
calibration:
  tension_levels_N: [1, 2, 3, 4, 5, 6, 7, 10, 20, 30, 40, 50]
  fit_max_tension_N: 7
