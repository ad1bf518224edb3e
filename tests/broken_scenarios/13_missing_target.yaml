# expect: reference.target_mm: missing; expected a list of 3 finite numbers each >= -100000 and <= 100000 (mm)
reference:
  type: fixed
