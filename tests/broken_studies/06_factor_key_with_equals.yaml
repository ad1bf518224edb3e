format: stylet-study/1
scenarios: [../../scenarios/paper/fixed_target_1.yaml]
factors:
  - {key: "controller.horizon=7", values: [3, 5]}
