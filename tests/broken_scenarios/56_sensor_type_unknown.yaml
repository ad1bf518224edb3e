# expect: sensor.type: expected one of ideal, gaussian, camera
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: webcam}
