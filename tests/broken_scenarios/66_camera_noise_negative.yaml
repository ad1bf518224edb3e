# expect: sensor.pixel_noise_std
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, pixel_noise_std: -1}
