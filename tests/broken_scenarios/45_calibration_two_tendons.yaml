# expect: bad_calibration_two_tendons.yaml:3:3: tendons: expected a list of 3 entries
reference: {type: fixed, target_mm: [0, 0, 10]}
plant: {input: tensions, mapping: {calibration_file: calibration_files/bad_calibration_two_tendons.yaml}}
