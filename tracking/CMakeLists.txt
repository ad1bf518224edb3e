#Tip detection in frames, localisation in mm and camera calibration.Knows images and cameras only.
add_library(stylet_tracking STATIC tip_tracker.cpp tip_localization.cpp camera_calibration.cpp)
    target_link_libraries(stylet_tracking PUBLIC stylet_camera PRIVATE ${OpenCV_LIBS} stylet_warnings)
        target_include_directories(stylet_tracking SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

            stylet_add_test(tip_tracker_test tip_tracker_test.cpp stylet_tracking stylet_render)
