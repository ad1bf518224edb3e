# expect: bad_calibration_scalar_entry.yaml:4:5: tendons[1]: expected a mapping with curvature_per_tension_per_mm_N
reference: {type: fixed, target_mm: [0, 0, 10]}
controller: {mapping: {calibration_file: calibration_files/bad_calibration_scalar_entry.yaml}}
