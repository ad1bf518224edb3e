# Tip detection in frames, localisation in mm and camera calibration. Knows images and cameras only.
add_library(stylet_tracking STATIC tip_tracker.cpp tip_localization.cpp camera_calibration.cpp)
target_link_libraries(stylet_tracking PUBLIC stylet_camera PRIVATE ${OpenCV_LIBS} stylet_warnings)
target_include_directories(stylet_tracking SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

stylet_add_test(tip_tracker_test tip_tracker_test.cpp stylet_tracking stylet_render)

# A bench's cameras set up: the camera file format (YAML) and the calibration procedure, which renders the
# calibration target's views with render/ and calibrates from what the tracker finds in them.
add_library(stylet_camera_setup STATIC camera_file.cpp calibration_views.cpp camera_calibration_procedure.cpp)
target_link_libraries(stylet_camera_setup PUBLIC stylet_tracking stylet_camera PRIVATE stylet_render stylet_strict_yaml stylet_warnings)

stylet_add_test(camera_calibration_procedure_test camera_calibration_procedure_test.cpp stylet_camera_setup stylet_render)
