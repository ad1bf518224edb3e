# expect: safety.max_solver_failure_fraction: expected a finite number >= 0 and <= 1, got "2"
reference: {type: fixed, target_mm: [0, 0, 10]}
safety: {max_solver_failure_fraction: 2}
