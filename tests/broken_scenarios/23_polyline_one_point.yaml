# expect: reference: polyline needs at least 2 waypoints
reference:
  type: polyline
  waypoints_mm: [[0, 0, 0]]
