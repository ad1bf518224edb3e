# expect: plant.initial_direction: must not be the zero vector
plant: {initial_direction: [0, 0, 0]}
reference: {type: fixed, target_mm: [0, 0, 10]}
