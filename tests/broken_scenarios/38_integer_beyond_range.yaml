# expect: steps: expected an integer >= 1 and <= 100000000, got "3000000000"
reference: {type: fixed, target_mm: [0, 0, 10]}
steps: 3000000000
