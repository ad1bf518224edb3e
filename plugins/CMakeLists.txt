# The plugin ABI and SDK (include/stylet), the loader, and the plugin targets. Plugins export only their entry
# function.
add_library(stylet_plugin_sdk INTERFACE)
target_include_directories(stylet_plugin_sdk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(stylet_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
add_library(stylet::plugin_sdk ALIAS stylet_plugin_sdk)
install(TARGETS stylet_plugin_sdk EXPORT styletTargets)
install(DIRECTORY include/stylet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_library(stylet_plugin_support STATIC plugin_config.cpp calibration_file.cpp abi_conversion.cpp plant_driver_plugin.cpp)
target_link_libraries(stylet_plugin_support PUBLIC stylet_simulation stylet_plugin_sdk stylet_strict_yaml PRIVATE stylet_warnings)

add_library(stylet_plugin_loader STATIC plugin_loader.cpp plugin_configuration.cpp)
target_link_libraries(stylet_plugin_loader PUBLIC stylet_simulation stylet_plugin_sdk PRIVATE stylet_plugin_support stylet_warnings ${CMAKE_DL_LIBS})
target_compile_definitions(stylet_plugin_loader PRIVATE
  STYLET_BUILD_PLUGIN_DIR="${STYLET_OUTPUT_DIR}" STYLET_INSTALL_PLUGIN_DIR="${STYLET_INSTALL_PLUGIN_DIR}"
  STYLET_RELATIVE_PLUGIN_DIR="../${CMAKE_INSTALL_LIBDIR}/stylet")

# stylet_add_plugin(<kind> <name> SOURCES sources... LIBS libs...): a shipped plugin, installed.
function(stylet_add_plugin kind name)
  cmake_parse_arguments(PLUGIN "" "" "SOURCES;LIBS" ${ARGN})
  stylet_plugin_library(${kind} ${name} SOURCES ${PLUGIN_SOURCES})
  target_link_libraries(stylet_${kind}_${name} PRIVATE ${PLUGIN_LIBS} stylet_warnings)
  install(TARGETS stylet_${kind}_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stylet)
endfunction()

stylet_add_plugin(controller bilinear_mpc SOURCES bilinear_mpc/bilinear_mpc_plugin.cpp
                  LIBS stylet_plugin_support stylet_controller)
stylet_add_plugin(driver geometric SOURCES geometric_driver/geometric_driver_plugin.cpp
                  LIBS stylet_plugin_support stylet_simulation)
stylet_add_plugin(driver multibody SOURCES multibody_driver/multibody_driver_plugin.cpp
                  LIBS stylet_plugin_support stylet_multibody)
stylet_add_plugin(driver bench SOURCES bench_driver/bench_driver_plugin.cpp LIBS stylet_bench_link stylet_plugin_sdk)
stylet_add_test(calibration_file_test calibration_file_test.cpp stylet_plugin_support)
