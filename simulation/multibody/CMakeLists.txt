# The multibody stylet in the tissue spring field. Only dynamic_stylet.cpp (the dynamic cross-check) includes
# Simbody in the shipped library; stylet_chain.cpp (the Simbody Gimbal chain the tests check the closed-form
# kinematics against) is a test-only library.
find_package(Simbody 3.7 REQUIRED CONFIG)

add_library(stylet_multibody STATIC
  tissue_channel.cpp
  tendon_route.cpp
  chain_kinematics.cpp
  chain_loads.cpp
  chain_force_derivatives.cpp
  chain_tangent_solver.cpp
  dynamic_stylet.cpp
  quasi_static_stylet.cpp
  quasi_static_forces.cpp
  quasi_static_solver.cpp
  multibody_plant.cpp)
target_link_libraries(stylet_multibody PUBLIC stylet_simulation PRIVATE SimTKsimbody SimTKmath SimTKcommon
                      stylet_warnings)
# Debian's SimTKcommon is built without NDEBUG and its State internals change layout with it: a Simbody
# translation unit compiled with -DNDEBUG crashes in realizeTopology. Keep optimisation, drop NDEBUG.
# Simbody 3.7's index types make == ambiguous under C++20's rewritten comparisons: this file is C++17.
# GCC 12 reads Simbody's strided Row::operator[] as out of bounds once sanitizers change the inlining.
set_source_files_properties(stylet_chain.cpp dynamic_stylet.cpp PROPERTIES COMPILE_OPTIONS
                            "-UNDEBUG;-DEIGEN_NO_DEBUG;-std=c++17;-Wno-array-bounds")

stylet_add_test(tissue_channel_test tissue_channel_test.cpp stylet_multibody)
stylet_add_test(tendon_route_test tendon_route_test.cpp stylet_multibody)
stylet_add_test(multibody_plant_test multibody_plant_test.cpp stylet_multibody)
# The Simbody reference chain, for the kinematics test only.
add_library(stylet_simbody_reference_chain STATIC EXCLUDE_FROM_ALL stylet_chain.cpp)
target_link_libraries(stylet_simbody_reference_chain PUBLIC stylet_multibody PRIVATE SimTKsimbody SimTKmath SimTKcommon
                      stylet_warnings)
stylet_add_test(chain_kinematics_test chain_kinematics_test.cpp stylet_simbody_reference_chain)
stylet_add_test(chain_force_derivatives_test chain_force_derivatives_test.cpp stylet_multibody)
stylet_add_test(chain_tangent_solver_test chain_tangent_solver_test.cpp stylet_multibody)
stylet_add_test(quasi_static_stylet_test quasi_static_stylet_test.cpp stylet_multibody)
stylet_add_test(dynamic_stylet_test dynamic_stylet_test.cpp stylet_multibody)
