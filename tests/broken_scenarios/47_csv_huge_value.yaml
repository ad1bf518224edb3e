# expect: bad_waypoints_huge.csv:3: a value beyond 1e7 (s or mm)
reference: {type: csv, file: bad_waypoints_huge.csv}
