# expect: :3:12: controller.horizon: expected an integer >= 1 and <= 200, got "five"
controller:
  horizon: five
reference: {type: fixed, target_mm: [0, 0, 10]}
