# expect: bad_calibration_duplicate.yaml:4:1: tendons: duplicate key (first given on line 2)
reference: {type: fixed, target_mm: [0, 0, 10]}
controller: {mapping: {calibration_file: calibration_files/bad_calibration_duplicate.yaml}}
