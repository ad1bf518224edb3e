# expect: safety.max_consecutive_overruns:
reference: {type: fixed, target_mm: [0, 0, 10]}
safety: {max_consecutive_overruns: 0}
