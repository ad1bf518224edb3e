# expect: 36_duplicate_top_key.yaml:4:1: steps: duplicate key (first given on line 3)
reference: {type: fixed, target_mm: [0, 0, 10]}
steps: 100
steps: 200
