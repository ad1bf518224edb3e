format: stylet-camera/1
cameras:
  - name: top
    width_px: 640
    height_px: 480
    horizontal_fov_deg: 60
    focal_mm: 4
    eye_mm: [210, 0, 105]
    target_mm: [0, 0, 105]
    up: [0, -1, 0]
