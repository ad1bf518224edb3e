# expect: cameras[0]: pose rotation is not a rotation matrix
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, true_camera_file: camera_files/bad_camera_rotation.yaml}
