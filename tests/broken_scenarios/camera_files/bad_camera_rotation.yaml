format: stylet-camera/1
cameras:
  - name: top
    width_px: 640
    height_px: 480
    fx_px: 554
    fy_px: 554
    cx_px: 319.5
    cy_px: 239.5
    rotation:
      - [1, 0, 0]
      - [0, 2, 0]
      - [0, 0, 1]
    translation_mm: [0, 0, 200]
