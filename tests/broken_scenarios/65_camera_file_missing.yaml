# expect: sensor.camera_file: file not found
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, camera_file: camera_files/missing.yaml}
