# expect: reference: polyline waypoints must be distinct
reference:
  type: polyline
  waypoints_mm: [[0, 0, 0], [0, 0, 0], [0, 0, 10]]
