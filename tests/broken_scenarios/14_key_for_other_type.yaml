# expect: reference.radius_mm: not used when reference.type is fixed
reference: {type: fixed, target_mm: [0, 0, 10], radius_mm: 3}
