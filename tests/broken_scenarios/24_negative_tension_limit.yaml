# expect: plant.mapping.max_tension_N: expected a finite number > 0 (N), got "-7"
plant:
  mapping: {max_tension_N: -7}
reference: {type: fixed, target_mm: [0, 0, 10]}
