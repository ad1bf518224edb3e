# A driver plugin built against the installed stylet SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<stylet install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(stylet_minimal_driver LANGUAGES CXX)
if(NOT TARGET stylet::plugin_sdk)
  find_package(stylet 0.4 REQUIRED CONFIG)
endif()
stylet_plugin_library(driver minimal_driver SOURCES minimal_driver.cpp)
