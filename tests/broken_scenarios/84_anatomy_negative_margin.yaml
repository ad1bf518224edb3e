# expect: 5:80: anatomy.organs.bladder.margin_mm: expected a finite number >= 0
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    bladder: {shape: sphere, center_mm: [0, 30, 80], radius_mm: 10, margin_mm: -1}
