# expect: 53_alias_contains_itself.yaml:4:12: an alias inside the node its own anchor names
reference: {type: fixed, target_mm: [0, 0, 10]}
plant: &loop
  mapping: *loop
