format: stylet-study/1
scenarios: [../../scenarios/paper/fixed_target_1.yaml]
uses:
  left: parts/diamond_1.yaml
  right: parts/diamond_1.yaml
