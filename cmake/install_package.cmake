# The installed SDK: headers under include/stylet (plugins/CMakeLists.txt), the CMake package
# lib/cmake/stylet (find_package(stylet) -> stylet::plugin_sdk, stylet_plugin_library()), the plugins and
# the command.
include(CMakePackageConfigHelpers)
set(STYLET_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stylet)
set(STYLET_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/stylet)
file(READ ${PROJECT_SOURCE_DIR}/plugins/include/stylet/plugin_api.h stylet_api_header)
string(REGEX MATCH "#define STYLET_PLUGIN_ABI_VERSION ([0-9]+)u" _ "${stylet_api_header}")
set(STYLET_PLUGIN_ABI_VERSION ${CMAKE_MATCH_1})
install(EXPORT styletTargets NAMESPACE stylet:: DESTINATION ${STYLET_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/styletConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/styletConfig.cmake INSTALL_DESTINATION ${STYLET_CMAKE_INSTALL_DIR}
                              PATH_VARS STYLET_PLUGIN_INSTALL_DIR)
# A plugin asking for an SDK version gets that one or any newer: the SDK header only grows within a plugin ABI,
# and the ABI's major version is checked by the host when it loads the plugin (a mismatch is refused there).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/styletConfigVersion.cmake COMPATIBILITY AnyNewerVersion)
install(FILES ${CMAKE_BINARY_DIR}/styletConfig.cmake ${CMAKE_BINARY_DIR}/styletConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/styletPlugin.cmake DESTINATION ${STYLET_CMAKE_INSTALL_DIR})
