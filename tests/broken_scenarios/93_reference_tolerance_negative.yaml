# expect: reference.tolerance_mm: expected a finite number >= 0
reference: {type: fixed, target_mm: [0, 0, 100], tolerance_mm: -1}
