# expect: reference.target_mm: expected a list of 3 finite numbers each >= -100000 and <= 100000 (mm), got a list of 2
reference: {type: fixed, target_mm: [0, 10]}
