format: stylet-study/1
scenarios: [../../../scenarios/paper/fixed_target_1.yaml]
uses:
  left: diamond_8.yaml
  right: diamond_8.yaml
