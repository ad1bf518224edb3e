# expect: nested deeper than 64 levels (an alias that contains itself?)
reference: {type: fixed, target_mm: [0, 0, 10]}
plant: &loop
  mapping: *loop
