# expect: plant.tissue.young_modulus_N_mm2: expected a finite number > 0 and <= 100000 (N/mm^2), got "-0.19"
mode: open_loop
plant: {driver: multibody, tissue: {young_modulus_N_mm2: -0.19}}
open_loop:
  profile:
    - [0, 20, -1, 0, 0]
