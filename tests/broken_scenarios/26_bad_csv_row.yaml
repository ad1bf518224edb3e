# expect: bad_waypoints.csv:3: expected 4 numbers time_s,x_mm,y_mm,z_mm
reference: {type: csv, file: bad_waypoints.csv}
