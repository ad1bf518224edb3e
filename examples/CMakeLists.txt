# The SDK examples, also built in the tree so that their keys are documented with the rest; a test builds
# them again out of tree against the installed package.
add_subdirectory(minimal_controller)
add_subdirectory(minimal_driver)
target_link_libraries(stylet_controller_minimal_controller PRIVATE stylet_warnings)
target_link_libraries(stylet_driver_minimal_driver PRIVATE stylet_warnings)
add_dependencies(stylet stylet_controller_minimal_controller stylet_driver_minimal_driver)
