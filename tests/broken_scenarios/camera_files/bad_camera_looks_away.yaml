format: stylet-camera/1
cameras:
  - name: away
    width_px: 640
    height_px: 480
    horizontal_fov_deg: 60
    eye_mm: [210, 0, 105]
    target_mm: [420, 0, 105]
    up: [0, -1, 0]
