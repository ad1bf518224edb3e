# The bench wire protocol's C99 codec (docs/PROTOCOL.md): shared by the host's bench driver, the emulator and
# firmware; no allocation, no OS calls.
add_library(stylet_bench_protocol STATIC stylet_bench_protocol.c)
target_include_directories(stylet_bench_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(stylet_bench_protocol PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(stylet_bench_protocol PRIVATE stylet_warnings)

stylet_add_test(stylet_bench_protocol_test stylet_bench_protocol_test.cpp stylet_bench_protocol)
