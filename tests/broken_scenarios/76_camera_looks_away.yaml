# expect: sensor.camera_file: camera away does not see the insertion direction at the entry point
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, views: 1, camera_file: camera_files/bad_camera_looks_away.yaml}
