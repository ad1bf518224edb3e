# expect: bad_camera_nested_aliases.yaml:6:36: more than 100000 nodes once its aliases are expanded
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, camera_file: camera_files/bad_camera_nested_aliases.yaml}
