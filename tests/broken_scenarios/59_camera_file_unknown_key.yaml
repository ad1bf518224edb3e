# expect: bad_camera_unknown_key.yaml:7:5: cameras[0].focal_mm: unknown key
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, camera_file: camera_files/bad_camera_unknown_key.yaml}
