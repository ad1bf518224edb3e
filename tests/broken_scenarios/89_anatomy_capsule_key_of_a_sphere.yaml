# expect: anatomy.organs.rectum.start_mm: not used when anatomy.organs.rectum.shape is sphere
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    rectum: {shape: sphere, center_mm: [0, -30, 60], radius_mm: 10, start_mm: [0, 0, 0], margin_mm: 2}
