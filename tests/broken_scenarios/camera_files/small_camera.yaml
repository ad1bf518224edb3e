format: stylet-camera/1
cameras:
  - name: top
    width_px: 320
    height_px: 240
    horizontal_fov_deg: 60
    eye_mm: [210, 0, 105]
    target_mm: [0, 0, 105]
    up: [0, -1, 0]
