# expect: sensor.latency_frames: a latency of 0.666667 s is longer than sensor.max_lost_s (0.5 s)
reference: {type: fixed, target_mm: [0, 0, 10]}
sensor: {type: camera, views: 1, frame_rate_hz: 30, latency_frames: 20}
