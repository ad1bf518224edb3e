# expect: :2:8: plant: expected a mapping (section), got "geometric"
plant: geometric
reference: {type: fixed, target_mm: [0, 0, 10]}
