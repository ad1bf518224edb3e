# The camera model (pure maths, shared with the tracker) and the OSMesa renderer of plain scenes.
add_library(stylet_camera STATIC camera_model.cpp bench_cameras.cpp)
target_include_directories(stylet_camera PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_camera PUBLIC Eigen3::Eigen PRIVATE stylet_warnings)

add_library(stylet_render STATIC scene_mesh.cpp osmesa_renderer.cpp frame_effects.cpp)
target_link_libraries(stylet_render PUBLIC stylet_camera PRIVATE PkgConfig::OSMESA stylet_warnings)

stylet_add_test(camera_model_test camera_model_test.cpp stylet_camera ${OpenCV_LIBS})
stylet_add_test(osmesa_renderer_test osmesa_renderer_test.cpp stylet_render)
stylet_add_test(frame_effects_test frame_effects_test.cpp stylet_render)

add_library(stylet_video STATIC video_encoder.cpp)
target_link_libraries(stylet_video PRIVATE PkgConfig::FFMPEG stylet_warnings)
target_include_directories(stylet_video PUBLIC ${PROJECT_SOURCE_DIR})
stylet_add_test(video_encoder_test video_encoder_test.cpp stylet_video)
