# The Python package `stylet` (docs/python.md): a compiled core (pybind11) and a pure-Python layer, built into
# build/python/stylet against Debian's /usr/bin/python3 and its NumPy, and installed beside the SDK.
# python3 is no sanitized program: an instrumented module would not load into it (scripts/test.sh tests it).
if(STYLET_SANITIZE)
  message(STATUS "stylet: no Python package in a sanitizer build")
  return()
endif()
# Debian's interpreter, whose NumPy and pytest the package is built and tested with (a python3 earlier on PATH
# may be another); -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "stylet: pybind11 or Python 3 not found: no Python package (scripts/install_dependencies.sh)")
  return()
endif()

set(STYLET_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/stylet)
pybind11_add_module(stylet_python MODULE NO_EXTRAS
  module/stylet_module.cpp
  module/bind_runs.cpp
  module/bind_stepping.cpp
  python_interruption.cpp)
set_target_properties(stylet_python PROPERTIES OUTPUT_NAME _stylet LIBRARY_OUTPUT_DIRECTORY ${STYLET_PYTHON_PACKAGE_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# python_interruption.cpp stands for the host's signal handling (stylet_interruption is never pulled in).
target_link_libraries(stylet_python PRIVATE stylet_app stylet_warnings ${CMAKE_DL_LIBS})
target_include_directories(stylet_python PRIVATE ${PROJECT_SOURCE_DIR})
# Installed, the package is lib/python3/dist-packages/stylet and the plugins ${CMAKE_INSTALL_LIBDIR}/stylet.
target_compile_definitions(stylet_python PRIVATE STYLET_BUILD_PLUGIN_DIR="${STYLET_OUTPUT_DIR}"
  STYLET_PYTHON_RELATIVE_PLUGIN_DIR="../../../../${CMAKE_INSTALL_LIBDIR}/stylet")
add_dependencies(stylet_python stylet_controller_bilinear_mpc stylet_driver_geometric stylet_driver_multibody
                 stylet_media stylet_mesh)

# The pure-Python layer and the type stubs, copied beside the core.
set(STYLET_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file ${STYLET_PYTHON_FILES})
  add_custom_command(OUTPUT ${STYLET_PYTHON_PACKAGE_DIR}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/stylet/${file}
                             ${STYLET_PYTHON_PACKAGE_DIR}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stylet/${file})
  list(APPEND STYLET_PYTHON_OUTPUTS ${STYLET_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(stylet_python_files ALL DEPENDS ${STYLET_PYTHON_OUTPUTS})
add_dependencies(stylet_python stylet_python_files)

install(TARGETS stylet_python LIBRARY DESTINATION lib/python3/dist-packages/stylet)
foreach(file ${STYLET_PYTHON_FILES})
  install(FILES stylet/${file} DESTINATION lib/python3/dist-packages/stylet)
endforeach()

# pytest on Debian's interpreter, by ctest: the package from the build tree, the plugins beside `stylet`.
add_test(NAME Python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Python.pytest PROPERTIES
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;STYLET_PLUGIN_PATH=${STYLET_OUTPUT_DIR};STYLET_BINARY=${STYLET_OUTPUT_DIR}/stylet;STYLET_TEST_PLUGIN_DIR=${CMAKE_BINARY_DIR}/test_plugins"
  TIMEOUT 900)
