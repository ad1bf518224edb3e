# expect: :4:69: sensor.latency_frames: a latency of 1 s is not shorter than the run (0.5 s)
reference: {type: fixed, target_mm: [0, 0, 10]}
duration_s: 0.5
sensor: {type: camera, views: 1, frame_rate_hz: 30, latency_frames: 30, max_lost_s: 2}
