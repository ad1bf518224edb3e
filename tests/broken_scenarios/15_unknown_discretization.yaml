# expect: plant.discretization: expected one of euler, euler_normalized, exact, got "rk4"
plant: {discretization: rk4}
reference: {type: fixed, target_mm: [0, 0, 10]}
