# expect: sensor.tracker.threshold
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, tracker: {threshold: 300}}
