# expect: controller.mapping.calibration_file: file not found:
controller:
  mapping: {calibration_file: missing_calibration.yaml}
reference: {type: fixed, target_mm: [0, 0, 10]}
