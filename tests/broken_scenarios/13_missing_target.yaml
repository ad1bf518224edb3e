# expect: reference.target_mm: missing; expected a list of 3 finite numbers (mm)
reference:
  type: fixed
