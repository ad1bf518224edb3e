# stylet_plugin_library(<controller|driver> <name> SOURCES <sources>...)
#
# Builds a stylet plugin: a module library named libstylet_<kind>_<name>.so that exports only its entry
# function, linked against the plugin SDK (stylet::plugin_sdk). The target is stylet_<kind>_<name>. Part of
# the installed SDK (find_package(stylet)) and used by the project's own plugins.
function(stylet_plugin_library kind name)
  cmake_parse_arguments(PLUGIN "" "" "SOURCES" ${ARGN})
  if(NOT kind STREQUAL "controller" AND NOT kind STREQUAL "driver")
    message(FATAL_ERROR "stylet_plugin_library: kind must be controller or driver, not '${kind}'")
  endif()
  set(target stylet_${kind}_${name})
  add_library(${target} MODULE ${PLUGIN_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
  target_compile_features(${target} PRIVATE cxx_std_17)
  target_link_libraries(${target} PRIVATE stylet::plugin_sdk)
  # Every symbol must resolve at link time, except under clang's sanitizers, whose runtime only the executable
  # carries.
  if(NOT STYLET_PLUGIN_ALLOW_UNDEFINED)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()
