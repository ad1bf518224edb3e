# expect: sensor.plane_normal: must not be zero
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, plane_normal: [0, 0, 0]}
