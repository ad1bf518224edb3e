# Per-tendon calibration of a stylet whose tendon 1 channel sits closer to the axis (0.40 mm instead of
# 0.6 mm: a channel offset), as a manufacturing asymmetry would. Its c comes out ~1/3 lower than tendons 2-3.
description: Calibration of the asymmetric stylet (tendon 1 channel offset)
mode: calibration
plant:
  driver: multibody
  stylet:
    tendon_radius_mm: [0.40, 0.6, 0.6]
calibration:
  tension_levels_N: [1, 2, 3, 4, 5, 6, 7]
