# The host's clock, absolute-time sleeps and optional real-time scheduling: for the run loop and the bench.
add_library(stylet_realtime STATIC monotonic_clock.cpp realtime_setup.cpp)
target_include_directories(stylet_realtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_realtime PRIVATE stylet_warnings)

stylet_add_test(monotonic_clock_test monotonic_clock_test.cpp stylet_realtime)
