# expect: bad_calibration_nested_aliases.yaml:6:36: more than 100000 nodes once its aliases are expanded
reference: {type: fixed, target_mm: [0, 0, 10]}
controller: {mapping: {calibration_file: calibration_files/bad_calibration_nested_aliases.yaml}}
