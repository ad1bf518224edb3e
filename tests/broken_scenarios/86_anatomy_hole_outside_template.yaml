# expect: anatomy.template.hole: "F2" is not a hole of the template (A1 to E5)
reference: {type: anatomy_target}
anatomy:
  target_mm: [0, 0, 120]
  template: {rows: 5, columns: 5, spacing_mm: 10, hole: F2}
