# expect: 35_duplicate_key.yaml:5:3: controller.horizon: duplicate key (first given on line 4)
reference: {type: fixed, target_mm: [0, 0, 10]}
controller:
  horizon: 5
  horizon: 8
