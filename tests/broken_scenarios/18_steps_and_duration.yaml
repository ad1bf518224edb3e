# expect: duration_s: give steps or duration_s, not both
steps: 100
duration_s: 5
reference: {type: fixed, target_mm: [0, 0, 10]}
