add_executable(stylet_benchmarks mpc_benchmarks.cpp)
target_link_libraries(stylet_benchmarks PRIVATE stylet_app benchmark::benchmark stylet_warnings)
add_dependencies(stylet_benchmarks stylet_controller_bilinear_mpc stylet_driver_geometric)

add_executable(stylet_multibody_benchmarks multibody_benchmarks.cpp)
target_link_libraries(stylet_multibody_benchmarks PRIVATE stylet_multibody benchmark::benchmark stylet_warnings)

add_executable(stylet_camera_benchmarks camera_benchmarks.cpp)
target_link_libraries(stylet_camera_benchmarks PRIVATE stylet_camera_app stylet_app_io stylet_interruption stylet_multibody benchmark::benchmark
                      stylet_warnings)

add_executable(stylet_anatomy_benchmarks anatomy_benchmarks.cpp)
target_link_libraries(stylet_anatomy_benchmarks PRIVATE stylet_anatomy_mesh stylet_controller benchmark::benchmark stylet_warnings)
