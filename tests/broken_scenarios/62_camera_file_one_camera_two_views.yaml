# expect: one_camera.yaml has 1 camera(s); sensor.views = 2 needs 2
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, views: 2, camera_file: camera_files/one_camera.yaml}
