# The camera model (pure maths, shared with the tracker), the OSMesa renderer of plain scenes, the bench scene
# drawn from a plant's shape, and videos with their overlays.
add_library(stylet_camera STATIC camera_model.cpp bench_cameras.cpp)
target_include_directories(stylet_camera PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_camera PUBLIC Eigen3::Eigen PRIVATE stylet_warnings)

add_library(stylet_render STATIC scene_mesh.cpp osmesa_renderer.cpp frame_effects.cpp bench_scene.cpp)
target_link_libraries(stylet_render PUBLIC stylet_camera PRIVATE PkgConfig::OSMESA stylet_warnings)

stylet_add_test(camera_model_test camera_model_test.cpp stylet_camera ${OpenCV_LIBS})
stylet_add_test(osmesa_renderer_test osmesa_renderer_test.cpp stylet_render)
stylet_add_test(frame_effects_test frame_effects_test.cpp stylet_render)

add_library(stylet_video STATIC video_encoder.cpp)
target_link_libraries(stylet_video PRIVATE PkgConfig::FFMPEG stylet_warnings)
target_include_directories(stylet_video PUBLIC ${PROJECT_SOURCE_DIR})
stylet_add_test(video_encoder_test video_encoder_test.cpp stylet_video)

# shapes.csv, the shape at every step that a video is rendered from.
add_library(stylet_shape_frames STATIC shape_frames.cpp)
target_include_directories(stylet_shape_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_shape_frames PUBLIC stylet_checked_output Eigen3::Eigen PRIVATE stylet_regular_input_file stylet_warnings)

# What a video shows over the render: text, the tips and the strip of error and tensions (OpenCV drawing).
add_library(stylet_video_overlay STATIC video_overlay.cpp)
target_link_libraries(stylet_video_overlay PUBLIC stylet_camera PRIVATE ${OpenCV_LIBS} stylet_warnings)
target_include_directories(stylet_video_overlay SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
