# expect: plant.initial_position_mm: expected a list of 3 finite numbers (mm)
plant: {initial_position_mm: [0, .inf, 0]}
reference: {type: fixed, target_mm: [0, 0, 10]}
