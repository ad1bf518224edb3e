format: stylet-study/1
scenarios: [../../scenarios/paper/fixed_target_1.yaml]
variables:
  c: {file: parts, key: a}
