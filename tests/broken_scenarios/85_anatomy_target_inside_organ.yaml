# expect: anatomy.target_mm: the target lies inside sigmoid
reference: {type: anatomy_target}
anatomy:
  target_mm: [2, 0, 120]
  organs:
    sigmoid: {shape: ellipsoid, center_mm: [0, 0, 120], radii_mm: [10, 6, 8], margin_mm: 3}
