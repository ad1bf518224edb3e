# expect: reference.file: file not found:
reference: {type: csv, file: no_such_waypoints.csv}
