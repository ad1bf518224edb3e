# A controller plugin built against the installed stylet SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<stylet install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(stylet_minimal_controller LANGUAGES CXX)
if(NOT TARGET stylet::plugin_sdk)  # inside the stylet tree the SDK target exists already
  find_package(stylet 0.4 REQUIRED CONFIG)
endif()
stylet_plugin_library(controller minimal_controller SOURCES minimal_controller.cpp)
