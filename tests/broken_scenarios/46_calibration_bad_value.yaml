# expect: bad_calibration_negative.yaml:4:5: tendons[1]: curvature per tension must be a finite number > 0
reference: {type: fixed, target_mm: [0, 0, 10]}
controller: {mapping: {calibration_file: calibration_files/bad_calibration_negative.yaml}}
