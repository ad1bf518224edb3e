# Deliberately broken plugins and plugins built against other headers, kept out of the real plugin folder.
set(STYLET_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
foreach(variant_name IN ITEMS "0;valid" "1;no_entry" "2;abi3" "3;bad_size" "4;nan_after_3" "5;never_converges" "6;aborts_after_3")
  list(GET variant_name 0 variant)
  list(GET variant_name 1 name)
  add_library(stylet_controller_test_${name} MODULE plugins/test_controller_plugin.cpp)
  target_link_libraries(stylet_controller_test_${name} PRIVATE stylet_plugin_sdk)
  target_compile_definitions(stylet_controller_test_${name} PRIVATE STYLET_TEST_VARIANT=${variant})
  set_target_properties(stylet_controller_test_${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${STYLET_TEST_PLUGIN_DIR})
  list(APPEND STYLET_TEST_PLUGINS stylet_controller_test_${name})
endforeach()

# An older and a newer ABI 4 header, derived from the real one: the older lacks the driver's optional
# members and the measurement's tip age (the 4.0 minimum), the newer appends members to the driver table, the measurement and the command.
file(READ ${PROJECT_SOURCE_DIR}/plugins/include/stylet/plugin_api.h api_header)
string(REGEX REPLACE "  /\\* Optional: the plant's shape[^}]*} stylet_driver_api;" "} stylet_driver_api;"
       older_header "${api_header}")
# (and the measurement of before 4.6, without the tip's age)
string(REGEX REPLACE "  /\\* Added in 4.6 \\(STYLET_MEASURED_TIP_AGE\\)[^;]*tip_age_s;\n" ""
       older_header "${older_header}")
string(FIND "${older_header}" "tip_age_s;" older_has_tip_age)
string(REPLACE "} stylet_driver_api;" "  stylet_status (*future_call)(void* instance);\n} stylet_driver_api;"
       newer_header "${api_header}")
string(REPLACE "} stylet_measurement;" "  double future_quality;\n} stylet_measurement;" newer_header "${newer_header}")
string(REPLACE "} stylet_command;" "  double future_limit;\n} stylet_command;" newer_header "${newer_header}")
if(older_header STREQUAL api_header OR newer_header STREQUAL api_header OR NOT older_has_tip_age EQUAL -1)
  message(FATAL_ERROR "tests/CMakeLists.txt: could not derive the older/newer ABI headers")
endif()
foreach(age IN ITEMS older newer)
  file(WRITE ${CMAKE_BINARY_DIR}/abi_headers/${age}/stylet/plugin_api.h "${${age}_header}")
  add_library(stylet_driver_test_${age} MODULE plugins/test_driver_plugin.c)
  target_include_directories(stylet_driver_test_${age} BEFORE PRIVATE ${CMAKE_BINARY_DIR}/abi_headers/${age})
  set_target_properties(stylet_driver_test_${age} PROPERTIES PREFIX "lib" C_STANDARD 99 C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${STYLET_TEST_PLUGIN_DIR})
  target_link_libraries(stylet_driver_test_${age} PRIVATE m)
  list(APPEND STYLET_TEST_PLUGINS stylet_driver_test_${age})
endforeach()
target_compile_definitions(stylet_driver_test_newer PRIVATE STYLET_TEST_NEWER_HEADER)
add_library(stylet_driver_test_release_fails MODULE plugins/test_driver_plugin.c)
target_link_libraries(stylet_driver_test_release_fails PRIVATE stylet_plugin_sdk m)
target_compile_definitions(stylet_driver_test_release_fails PRIVATE STYLET_TEST_RELEASE_FAILS)
set_target_properties(stylet_driver_test_release_fails PROPERTIES PREFIX "lib" C_STANDARD 99 C_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${STYLET_TEST_PLUGIN_DIR})
list(APPEND STYLET_TEST_PLUGINS stylet_driver_test_release_fails)
add_library(stylet_driver_test_faults_past_5_mm MODULE plugins/test_driver_plugin.c)
target_link_libraries(stylet_driver_test_faults_past_5_mm PRIVATE stylet_plugin_sdk m)
target_compile_definitions(stylet_driver_test_faults_past_5_mm PRIVATE STYLET_TEST_FAULTS_PAST_5_MM)
set_target_properties(stylet_driver_test_faults_past_5_mm PROPERTIES PREFIX "lib" C_STANDARD 99
                      C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${STYLET_TEST_PLUGIN_DIR})
list(APPEND STYLET_TEST_PLUGINS stylet_driver_test_faults_past_5_mm)

stylet_add_test(plugin_loader_test plugin_loader_test.cpp stylet_app)
target_compile_definitions(plugin_loader_test PRIVATE STYLET_TEST_PLUGIN_DIR="${STYLET_TEST_PLUGIN_DIR}")
add_dependencies(plugin_loader_test ${STYLET_TEST_PLUGINS} stylet_controller_bilinear_mpc stylet_driver_geometric
                 stylet_driver_multibody)

stylet_add_test(cli_test cli_test.cpp stylet_app)
stylet_add_test(robustness_cli_test robustness_cli_test.cpp stylet_app)
stylet_add_test(safe_plant_cli_test safe_plant_cli_test.cpp stylet_app)
target_compile_definitions(safe_plant_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>")
add_dependencies(safe_plant_cli_test stylet)
stylet_add_test(tension_rate_cli_test tension_rate_cli_test.cpp stylet_app)
target_compile_definitions(tension_rate_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>")
add_dependencies(tension_rate_cli_test stylet)
stylet_add_realtime_test(bench_cli_test bench_cli_test.cpp stylet_app)
target_compile_definitions(bench_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>"
                           $<$<BOOL:${STYLET_SANITIZE}>:STYLET_SANITIZED>)
add_dependencies(bench_cli_test stylet)
find_package(PNG REQUIRED)  # the camera tests write large images row by row
stylet_add_test(camera_cli_test camera_cli_test.cpp stylet_app stylet_camera_app PNG::PNG)
target_compile_definitions(camera_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>"
                           STYLET_INSTALLED_MEDIA_MODULE="${STYLET_INSTALL_PLUGIN_DIR}/stylet-media.so"
                           $<$<BOOL:${STYLET_SANITIZE}>:STYLET_SANITIZED>)
add_dependencies(camera_cli_test stylet)
target_compile_definitions(robustness_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>"
                           STYLET_TEST_PLUGIN_DIR="${STYLET_TEST_PLUGIN_DIR}"
                           $<$<BOOL:${STYLET_SANITIZE}>:STYLET_SANITIZED>)
add_dependencies(robustness_cli_test stylet ${STYLET_TEST_PLUGINS})
target_compile_definitions(cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>" STYLET_PROJECT_VERSION="${PROJECT_VERSION}"
                           STYLET_TEST_PLUGIN_DIR="${STYLET_TEST_PLUGIN_DIR}")
add_dependencies(cli_test stylet ${STYLET_TEST_PLUGINS})

# The SDK's headers, as units.
stylet_add_test(sdk_key_table_test sdk/key_table_test.cpp stylet_plugin_sdk)
stylet_add_test(sdk_config_test sdk/config_test.cpp stylet_plugin_sdk)

# The SDK as a plugin author gets it: install, build the examples out of tree, run them (tests/sdk).
add_test(NAME Sdk.ExamplesBuildOutOfTreeAgainstTheInstalledPackageAndRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree_examples_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Sdk.ExamplesBuildOutOfTreeAgainstTheInstalledPackageAndRun PROPERTIES TIMEOUT 300)

stylet_add_test(study_cli_test study_cli_test.cpp stylet_app)
target_compile_definitions(study_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>"
                           STYLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STYLET_TEST_PLUGIN_DIR="${STYLET_TEST_PLUGIN_DIR}")
add_dependencies(study_cli_test stylet ${STYLET_TEST_PLUGINS})

# A job array on a real single-node Slurm that the script starts and stops (root only: skipped otherwise).
add_test(NAME SlurmStudy.AJobArrayGivesTheLocalTableAndAResubmissionRunsOnlyWhatIsMissing
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm_study_test.sh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmStudy.AJobArrayGivesTheLocalTableAndAResubmissionRunsOnlyWhatIsMissing PROPERTIES
                     ENVIRONMENT "STYLET=$<TARGET_FILE:stylet>;STYLET_PLUGIN_PATH=${STYLET_OUTPUT_DIR}"
                     SKIP_RETURN_CODE 77 TIMEOUT 1500)
stylet_add_test(hostile_input_cli_test hostile_input_cli_test.cpp stylet_app)
target_compile_definitions(hostile_input_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>"
                           STYLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hostile_input_cli_test stylet)
stylet_add_realtime_test(determinism_cli_test determinism_cli_test.cpp stylet_app)
target_compile_definitions(determinism_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>")
add_dependencies(determinism_cli_test stylet)
stylet_add_test(anatomy_cli_test anatomy_cli_test.cpp stylet_app stylet_camera_app)
target_compile_definitions(anatomy_cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>")
add_dependencies(anatomy_cli_test stylet)
