# expect: steps: expected an integer >= 1, got "210"
steps: "210"
reference: {type: fixed, target_mm: [0, 0, 10]}
