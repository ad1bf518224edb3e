# expect: sensor.frame_rate_hz
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, frame_rate_hz: 0}
