# expect: outputs.plots: expected true or false, got "maybe"
outputs: {plots: maybe}
reference: {type: fixed, target_mm: [0, 0, 10]}
