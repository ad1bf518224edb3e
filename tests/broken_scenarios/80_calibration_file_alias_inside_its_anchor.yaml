# expect: bad_calibration_alias_inside_its_anchor.yaml:6:46: an alias inside the node its own anchor names
reference: {type: fixed, target_mm: [0, 0, 10]}
controller: {mapping: {calibration_file: calibration_files/bad_calibration_alias_inside_its_anchor.yaml}}
