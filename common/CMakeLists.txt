# What every layer that reads or writes files shares: the strict YAML reader (duplicate keys and positions,
# for scenarios, plugin configuration and camera files) and checked output files (every write's error seen).
add_library(stylet_strict_yaml STATIC strict_yaml.cpp)
target_include_directories(stylet_strict_yaml PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_strict_yaml PUBLIC yaml-cpp::yaml-cpp PRIVATE stylet_warnings)

add_library(stylet_checked_output STATIC checked_output.cpp)
target_include_directories(stylet_checked_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_checked_output PRIVATE stylet_warnings)
stylet_add_test(strict_yaml_test strict_yaml_test.cpp stylet_strict_yaml)
stylet_add_test(checked_output_test checked_output_test.cpp stylet_checked_output)

# The check every input passes before it is opened: a regular file, not a FIFO, a folder or a device.
add_library(stylet_regular_input_file STATIC regular_input_file.cpp)
target_include_directories(stylet_regular_input_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_regular_input_file PRIVATE stylet_warnings)
stylet_add_test(regular_input_file_test regular_input_file_test.cpp stylet_regular_input_file)
