# expect: steps: expected an integer >= 1 and <= 100000000, got "210"
steps: "210"
reference: {type: fixed, target_mm: [0, 0, 10]}
