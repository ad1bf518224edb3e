# expect: sensor.views: expected an integer >= 1 and <= 2, got "3"
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, views: 3}
