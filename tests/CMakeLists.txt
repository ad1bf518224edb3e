# Deliberately broken plugins, kept out of the real plugin folder.
set(STYLET_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
foreach(variant_name IN ITEMS "0;valid" "1;no_entry" "2;bad_abi" "3;bad_size" "4;nan_after_3")
  list(GET variant_name 0 variant)
  list(GET variant_name 1 name)
  add_library(stylet_controller_test_${name} MODULE plugins/test_controller_plugin.cpp)
  target_include_directories(stylet_controller_test_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(stylet_controller_test_${name} PRIVATE STYLET_TEST_VARIANT=${variant})
  set_target_properties(stylet_controller_test_${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${STYLET_TEST_PLUGIN_DIR})
  list(APPEND STYLET_TEST_PLUGINS stylet_controller_test_${name})
endforeach()

stylet_add_test(plugin_loader_test plugin_loader_test.cpp stylet_app)
target_compile_definitions(plugin_loader_test PRIVATE STYLET_TEST_PLUGIN_DIR="${STYLET_TEST_PLUGIN_DIR}")
add_dependencies(plugin_loader_test ${STYLET_TEST_PLUGINS} stylet_controller_bilinear_mpc stylet_driver_geometric)

stylet_add_test(cli_test cli_test.cpp stylet_app)
target_compile_definitions(cli_test PRIVATE STYLET_BINARY="$<TARGET_FILE:stylet>"
                           STYLET_TEST_PLUGIN_DIR="${STYLET_TEST_PLUGIN_DIR}")
add_dependencies(cli_test stylet ${STYLET_TEST_PLUGINS})
