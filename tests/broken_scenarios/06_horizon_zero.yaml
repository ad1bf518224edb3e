# expect: controller.horizon: expected an integer >= 1 and <= 200, got "0"
controller: {horizon: 0}
reference: {type: fixed, target_mm: [0, 0, 10]}
