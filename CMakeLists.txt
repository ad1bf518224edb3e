cmake_minimum_required(VERSION 3.25)
project(stylet VERSION 0.4.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STYLET_WERROR "Treat warnings as errors" OFF)
option(STYLET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(STYLET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_library(stylet_warnings INTERFACE)
target_compile_options(stylet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion $<$<BOOL:${STYLET_WERROR}>:-Werror>)
# GCC 12 warns -Wrestrict inside libstdc++ for "literal" + std::string (GCC bug 105329), a false positive.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(stylet_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()

# All binaries and plugins land in one folder so the host finds plugins beside itself.
set(STYLET_OUTPUT_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${STYLET_OUTPUT_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${STYLET_OUTPUT_DIR})
include(GNUInstallDirs)
set(STYLET_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/stylet)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

# Adds a GoogleTest executable from one source file and registers its cases with ctest.
function(stylet_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main nlohmann_json::nlohmann_json stylet_warnings)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "STYLET_PLUGIN_PATH=${STYLET_OUTPUT_DIR}")
endfunction()

include(cmake/styletPlugin.cmake)

add_subdirectory(controller)
add_subdirectory(plugins)
add_subdirectory(simulation)
add_subdirectory(apps)
add_subdirectory(examples)
add_subdirectory(tests)
include(cmake/install_package.cmake)

find_package(benchmark CONFIG)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
