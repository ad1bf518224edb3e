# The bench: byte links (serial, TCP, pseudo-terminals), the host's side of the protocol, and the emulator
# (the firmware's side, emulated actuators, faults). Only the protocol codec crosses into firmware.
add_library(stylet_bench_link STATIC byte_link.cpp bench_host_session.cpp)
target_include_directories(stylet_bench_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_bench_link PUBLIC stylet_bench_protocol stylet_realtime PRIVATE stylet_warnings util)

add_library(stylet_bench_emulator STATIC bench_firmware.cpp emulated_actuators.cpp fault_plan.cpp bench_emulator.cpp)
target_link_libraries(stylet_bench_emulator PUBLIC stylet_bench_link stylet_simulation PRIVATE stylet_warnings)

stylet_add_test(bench_firmware_test bench_firmware_test.cpp stylet_bench_emulator)
stylet_add_test(emulated_actuators_test emulated_actuators_test.cpp stylet_bench_emulator)
stylet_add_test(fault_plan_test fault_plan_test.cpp stylet_bench_emulator)
stylet_add_realtime_test(bench_link_test bench_link_test.cpp stylet_bench_emulator)
