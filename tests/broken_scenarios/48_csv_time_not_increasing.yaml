# expect: bad_waypoints_time.csv:4: time_s must increase
reference: {type: csv, file: bad_waypoints_time.csv}
