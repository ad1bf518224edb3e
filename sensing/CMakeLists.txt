# The tip sensors the run loop can read through (simulation/tip_sensor.hpp is their interface): ideal,
# Gaussian noise, and the rendered camera with its tracker (apps/sensing/tip_sensor_registry builds them
# from a scenario's sensor.type); and the model-based tip estimator over any of them (estimator.type).
add_library(stylet_sensing STATIC gaussian_tip_sensor.cpp model_tip_estimator.cpp)
target_link_libraries(stylet_sensing PUBLIC stylet_simulation PRIVATE stylet_warnings)
# The camera sensor brings OpenCV and OSMesa: it lives in stylet-media.so (apps/media/media_module.hpp).
add_library(stylet_camera_sensor STATIC camera_tip_sensor.cpp)
target_link_libraries(stylet_camera_sensor PUBLIC stylet_simulation stylet_tracking stylet_camera_setup PRIVATE stylet_render stylet_warnings)

stylet_add_test(gaussian_tip_sensor_test gaussian_tip_sensor_test.cpp stylet_sensing)
stylet_add_test(model_tip_estimator_test model_tip_estimator_test.cpp stylet_sensing)
stylet_add_test(camera_tip_sensor_test camera_tip_sensor_test.cpp stylet_camera_sensor)
