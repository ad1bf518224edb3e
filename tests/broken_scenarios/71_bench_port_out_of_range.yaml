# expect: plant.port:
reference: {type: fixed, target_mm: [0, 0, 10]}
plant: {driver: bench, connection: tcp, port: 70000}
