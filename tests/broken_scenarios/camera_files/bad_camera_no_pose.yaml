format: stylet-camera/1
cameras:
  - name: top
    width_px: 640
    height_px: 480
    horizontal_fov_deg: 60
