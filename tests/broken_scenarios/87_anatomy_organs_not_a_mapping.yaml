# expect: anatomy.organs: expected a mapping of organ names to their keys, got a list of 2
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs: [bladder, rectum]
