format: stylet-study/1
scenarios: [../../../scenarios/paper/fixed_target_1.yaml]
uses:
  left: diamond_7.yaml
  right: diamond_7.yaml
