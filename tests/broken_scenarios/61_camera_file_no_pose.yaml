# expect: cameras[0].rotation: missing; give rotation and translation_mm, or eye_mm, target_mm and up
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, camera_file: camera_files/bad_camera_no_pose.yaml}
