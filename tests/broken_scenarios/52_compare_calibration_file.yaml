# expect: compare.mapping: calibration file
mode: open_loop
open_loop: {profile: [[0, 10, 0, 0, 0]]}
compare: {mapping: {calibration_file: calibration_files/bad_calibration_duplicate.yaml}}
