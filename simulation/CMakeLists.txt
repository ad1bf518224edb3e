# Plants, references, the sensor interface, safety and the run loop. Knows the controller math, not the plugins.
add_library(stylet_simulation STATIC
  geometric_plant.cpp
  reference_trajectory.cpp
  safety_limiter.cpp
  safety_supervisor.cpp
  plant_lifecycle.cpp
  safe_plant.cpp
  clearance_guard.cpp
  closed_loop_run.cpp
  run_metrics.cpp
  open_loop_profile.cpp)
target_link_libraries(stylet_simulation PUBLIC stylet_controller stylet_anatomy PRIVATE stylet_realtime stylet_warnings)

stylet_add_test(reference_trajectory_test reference_trajectory_test.cpp stylet_simulation)
stylet_add_test(safety_limiter_test safety_limiter_test.cpp stylet_simulation)
stylet_add_test(safety_supervisor_test safety_supervisor_test.cpp stylet_simulation)
stylet_add_test(safe_plant_test safe_plant_test.cpp stylet_simulation)
stylet_add_realtime_test(closed_loop_run_test closed_loop_run_test.cpp stylet_simulation stylet_realtime)
stylet_add_test(clearance_guard_test clearance_guard_test.cpp stylet_simulation)
stylet_add_test(run_metrics_test run_metrics_test.cpp stylet_simulation)
stylet_add_test(geometric_plant_test geometric_plant_test.cpp stylet_simulation)
stylet_add_test(open_loop_profile_test open_loop_profile_test.cpp stylet_simulation)

add_subdirectory(multibody)
