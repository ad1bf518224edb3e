# expect: :2:17: plant.driver: libstylet_driver_no_such_plant.so: not found in
plant: {driver: no_such_plant}
reference: {type: fixed, target_mm: [0, 0, 10]}
