# Scenario files, run folders and the `stylet` command. yaml/json/CLI11 headers stay in these few files.
set(STYLET_VERSION_SOURCE ${CMAKE_BINARY_DIR}/generated/stylet_version.cpp)
add_custom_target(stylet_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${STYLET_VERSION_SOURCE}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${STYLET_VERSION_SOURCE}
  COMMENT "Recording the git commit")

# Files, folders, helper programs and signals, for every command.
# Uses io/interruption.hpp, implemented by stylet_interruption in the host and by media/forwarded_interruption
# in stylet-media.so.
add_library(stylet_app_io STATIC io/helper_program.cpp io/run_folder.cpp io/sha256.cpp
  io/output_is_input.cpp io/child_process.cpp io/private_temporary_folder.cpp)
target_include_directories(stylet_app_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_app_io PUBLIC stylet_checked_output stylet_regular_input_file PRIVATE stylet_warnings)
# Finds and opens the host's modules (stylet-media.so, stylet-mesh.so).
add_library(stylet_host_module STATIC io/host_module.cpp)
target_compile_definitions(stylet_host_module PRIVATE STYLET_INSTALL_MODULE_DIR="${STYLET_INSTALL_PLUGIN_DIR}"
                           STYLET_RELATIVE_MODULE_DIR="../${CMAKE_INSTALL_LIBDIR}/stylet")
target_include_directories(stylet_host_module PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_host_module PRIVATE stylet_app_io stylet_warnings ${CMAKE_DL_LIBS})
# The signal handlers and what arrived: one per process, the host's.
add_library(stylet_interruption STATIC io/interruption.cpp)
target_include_directories(stylet_interruption PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_interruption PRIVATE stylet_warnings)

# log.csv read back by column name: for `stylet video` (in stylet-media.so) and `stylet bench-compare`.
add_library(stylet_run_log STATIC video/run_log.cpp)
target_include_directories(stylet_run_log PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_run_log PUBLIC stylet_simulation PRIVATE stylet_regular_input_file stylet_warnings)

# organs.csv, the organs' surfaces a run writes and `stylet video` (in stylet-media.so) draws.
add_library(stylet_organ_surfaces STATIC run/organ_surfaces_file.cpp)
target_include_directories(stylet_organ_surfaces PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_organ_surfaces PUBLIC stylet_anatomy PRIVATE stylet_checked_output stylet_regular_input_file stylet_warnings)

# The camera commands (camera-calibrate, track, video) and image files. OpenCV and OSMesa stay behind these
# files and the libraries below.
add_library(stylet_camera_app STATIC
  camera/image_header.cpp
  camera/image_io.cpp
  camera/camera_calibrate_command.cpp
  camera/track_command.cpp
  video/video_command.cpp)
target_link_libraries(stylet_camera_app PUBLIC stylet_render stylet_tracking stylet_camera_setup stylet_sensing stylet_camera_sensor stylet_shape_frames stylet_video_overlay stylet_video stylet_run_log stylet_organ_surfaces stylet_app_io
                      PRIVATE ${OpenCV_LIBS} stylet_warnings)
target_include_directories(stylet_camera_app SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# What the media module's table names (media/media_module.hpp), for the host's loader and the module.
set(STYLET_MEDIA_DEFINITIONS STYLET_PROJECT_VERSION="${PROJECT_VERSION}")
# stylet-media.so: the camera commands and the camera sensor, loaded by the host when a command needs them,
# so a run without a camera starts without OpenCV, FFmpeg and OSMesa.
# A module of the host (apps/io/host_module.hpp): OUTPUT.so from SOURCES, linked with the libraries after LINKS.
function(stylet_add_host_module target output)
  cmake_parse_arguments(MODULE "" "" "SOURCES;LINKS" ${ARGN})
  add_library(${target} MODULE ${MODULE_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${output} CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(${target} PRIVATE ${STYLET_MEDIA_DEFINITIONS})
  target_link_libraries(${target} PRIVATE ${MODULE_LINKS} stylet_warnings)
  if(NOT STYLET_PLUGIN_ALLOW_UNDEFINED)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stylet)
endfunction()
stylet_add_host_module(stylet_media stylet-media
  SOURCES media/media_module_entry.cpp media/media_fingerprint.cpp media/forwarded_interruption.cpp
  LINKS stylet_camera_app)

# The host's side: finds and loads stylet-media.so.
add_library(stylet_media_loader STATIC media/media_module.cpp media/media_fingerprint.cpp)
target_compile_definitions(stylet_media_loader PRIVATE ${STYLET_MEDIA_DEFINITIONS})
target_link_libraries(stylet_media_loader PUBLIC stylet_simulation stylet_camera Eigen3::Eigen stylet_interruption
                      PRIVATE stylet_host_module stylet_warnings)
target_include_directories(stylet_media_loader PUBLIC ${PROJECT_SOURCE_DIR})
# stylet-mesh.so: organ meshes (Assimp, FCL), opened when a scenario names a mesh; and the host's side.
stylet_add_host_module(stylet_mesh stylet-mesh SOURCES mesh/mesh_module_entry.cpp mesh/mesh_fingerprint.cpp
  LINKS stylet_anatomy_mesh)
add_library(stylet_mesh_loader STATIC mesh/mesh_module.cpp mesh/mesh_fingerprint.cpp)
target_compile_definitions(stylet_mesh_loader PRIVATE ${STYLET_MEDIA_DEFINITIONS})
target_link_libraries(stylet_mesh_loader PUBLIC stylet_anatomy stylet_host_module PRIVATE stylet_warnings)

add_library(stylet_app STATIC
  scenario/scenario_schema.cpp
  scenario/anatomy_loading.cpp
  scenario/host_scenario_keys.cpp
  scenario/plugin_keys.cpp
  scenario/yaml_tree.cpp
  scenario/scenario_validator.cpp
  scenario/scenario_loader.cpp
  run/step_log.cpp
  run/gnuplot.cpp
  run/organ_plot_outlines.cpp
  run/run_plots.cpp
  calibrate/trajectory_csv.cpp
  calibrate/calibration_command.cpp
  calibrate/calibration_summary.cpp
  compare/compare_command.cpp
  compare/bench_comparison_command.cpp
  sweep/sweep_grid.cpp
  sweep/sweep_command.cpp
  study/factor_distribution.cpp
  study/study_definition.cpp
  study/study_plan.cpp
  study/run_outcome.cpp
  study/study_folder.cpp
  study/study_check.cpp
  study/study_runner.cpp
  study/study_command.cpp
  study/study_statistics.cpp
  study/runs_table.cpp
  study/study_report.cpp
  study/study_status.cpp
  study/tip_path_metrics.cpp
  study/convergence_analysis.cpp
  study/study_expression.cpp
  study/convergence_report.cpp
  study/paired_report.cpp
  study/slurm_submission.cpp
  run/organ_clearance_trace.cpp
  run/scenario_runner.cpp
  emulate/emulated_plant.cpp
  emulate/emulate_command.cpp
  command/scenario_batch.cpp
  command/plant_guard.cpp
  command/start_state_confirmation.cpp
  run/run_command.cpp
  scenario/validate_command.cpp
  plugins/plugins_command.cpp
  run/summary_file.cpp
  run/column_memory.cpp
  run/log_columns.cpp
  sensing/tip_sensor_registry.cpp
  summarize/summarize_command.cpp
  plan/plan_command.cpp
  ${STYLET_VERSION_SOURCE})
add_dependencies(stylet_app stylet_version_source)
target_link_libraries(stylet_app PUBLIC stylet_simulation stylet_realtime stylet_bench_emulator stylet_plugin_loader stylet_plugin_support stylet_sensing stylet_shape_frames stylet_run_log stylet_organ_surfaces stylet_media_loader stylet_mesh_loader stylet_host_module stylet_app_io stylet_interruption yaml-cpp::yaml-cpp
                      PRIVATE nlohmann_json::nlohmann_json stylet_warnings)

# The command line: one file per subcommand registers its arguments through cli/command_line.hpp; CLI11 is
# header-only and slow to compile, and cli/command_line.cpp is the only file that includes it.
add_library(stylet_cli STATIC
  cli/command_line.cpp
  cli/command_list.cpp
  cli/run_cli.cpp
  cli/validate_cli.cpp
  cli/calibrate_cli.cpp
  cli/compare_cli.cpp
  cli/sweep_cli.cpp
  cli/study_cli.cpp
  cli/camera_calibrate_cli.cpp
  cli/video_cli.cpp
  cli/track_cli.cpp
  cli/emulate_cli.cpp
  cli/bench_compare_cli.cpp
  cli/summarize_cli.cpp
  cli/plugins_cli.cpp
  cli/schema_cli.cpp
  cli/plan_cli.cpp)
target_link_libraries(stylet_cli PUBLIC stylet_app PRIVATE CLI11::CLI11 stylet_warnings)

add_executable(stylet stylet_main.cpp)
target_link_libraries(stylet PRIVATE stylet_cli stylet_warnings)
# The plugins are runtime dependencies: build them with the command.
add_dependencies(stylet stylet_controller_bilinear_mpc stylet_driver_geometric stylet_driver_multibody stylet_driver_bench
                 stylet_media stylet_mesh)
install(TARGETS stylet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

stylet_add_test(scenario_loader_test scenario/scenario_loader_test.cpp stylet_app)
stylet_add_test(settings_keys_test scenario/settings_keys_test.cpp stylet_app)
stylet_add_test(scenario_runner_test run/scenario_runner_test.cpp stylet_app)
stylet_add_test(organ_surfaces_file_test run/organ_surfaces_file_test.cpp stylet_organ_surfaces)
stylet_add_test(sha256_test io/sha256_test.cpp stylet_app_io)
stylet_add_test(run_folder_test io/run_folder_test.cpp stylet_app_io)
stylet_add_test(private_temporary_folder_test io/private_temporary_folder_test.cpp stylet_app_io)
stylet_add_test(sweep_grid_test sweep/sweep_grid_test.cpp stylet_app)
stylet_add_test(factor_distribution_test study/factor_distribution_test.cpp stylet_app)
stylet_add_test(study_definition_test study/study_definition_test.cpp stylet_app)
stylet_add_test(study_plan_test study/study_plan_test.cpp stylet_app)
stylet_add_test(run_outcome_test study/run_outcome_test.cpp stylet_app)
stylet_add_test(study_statistics_test study/study_statistics_test.cpp stylet_app)
stylet_add_test(runs_table_test study/runs_table_test.cpp stylet_app)
stylet_add_test(slurm_submission_test study/slurm_submission_test.cpp stylet_app)
stylet_add_test(study_status_test study/study_status_test.cpp stylet_app)
stylet_add_test(tip_path_metrics_test study/tip_path_metrics_test.cpp stylet_app)
stylet_add_test(column_memory_test run/column_memory_test.cpp stylet_app)
stylet_add_test(log_columns_test run/log_columns_test.cpp stylet_app)
stylet_add_test(step_log_test run/step_log_test.cpp stylet_app)
stylet_add_test(plan_command_test plan/plan_command_test.cpp stylet_app)
stylet_add_test(convergence_analysis_test study/convergence_analysis_test.cpp stylet_app)
stylet_add_test(study_expression_test study/study_expression_test.cpp stylet_app)
stylet_add_test(start_state_confirmation_test command/start_state_confirmation_test.cpp stylet_app)
stylet_add_test(track_command_test camera/track_command_test.cpp stylet_app stylet_camera_app)
stylet_add_test(image_header_test camera/image_header_test.cpp stylet_camera_app stylet_app_io stylet_interruption)
