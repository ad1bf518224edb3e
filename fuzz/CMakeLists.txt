# libFuzzer targets (clang, -DSTYLET_FUZZ=ON; scripts/fuzz.sh builds and runs them): the scenario loader, the
# CSV readers, the calibration file reader, the camera file reader, the bench protocol's decoder, study files,
# derived expressions and the plan command's options.
function(stylet_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND STYLET_FUZZERS ${name})
  set(STYLET_FUZZERS ${STYLET_FUZZERS} PARENT_SCOPE)
endfunction()

stylet_add_fuzzer(scenario_loader_fuzzer stylet_app)
stylet_add_fuzzer(csv_readers_fuzzer stylet_app)
stylet_add_fuzzer(calibration_file_fuzzer stylet_plugin_support)
stylet_add_fuzzer(camera_file_fuzzer stylet_camera_setup)
stylet_add_fuzzer(bench_protocol_fuzzer stylet_bench_protocol)
stylet_add_fuzzer(study_file_fuzzer stylet_app)
target_compile_definitions(study_file_fuzzer PRIVATE STYLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
stylet_add_fuzzer(study_expression_fuzzer stylet_app)
stylet_add_fuzzer(plan_options_fuzzer stylet_app)
# The scenario loader inspects and creates the plugins a scenario names, and checks a camera sensor's settings
# through stylet-media.so (found beside the fuzzer).
add_custom_target(stylet_fuzzers DEPENDS ${STYLET_FUZZERS} stylet_controller_bilinear_mpc stylet_driver_geometric
                                         stylet_driver_multibody stylet_media)
