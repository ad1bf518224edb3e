format: stylet-camera/1
cameras:
  - name: top
    width_px: 640
    height_px: 480
    horizontal_fov_deg: 60
    distortion: [-0.06, 0.012, 0, 0, 0]
    eye_mm: [210, 0, 105]
    target_mm: [0, 0, 105]
    up: [0, -1, 0]
