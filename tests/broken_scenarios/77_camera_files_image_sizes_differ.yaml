# expect: sensor.camera_file: camera 1 renders 640x480 px but the tracker's camera file says 320x240 px
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, views: 1, true_camera_file: camera_files/one_camera.yaml, camera_file: camera_files/small_camera.yaml}
