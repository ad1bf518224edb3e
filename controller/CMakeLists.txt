# Pure math: the geometric model, the MPC, the input mapping and calibration fits. Eigen + NLopt only.
add_library(stylet_controller STATIC
  geometric_model.cpp
  tendon_curvature_curve.cpp
  tension_mapping.cpp
  bilinear_mpc.cpp
  tension_space_ilqr.cpp
  calibration_fit.cpp
  entry_planner.cpp)
target_include_directories(stylet_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_controller PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt stylet_warnings)
target_compile_definitions(stylet_controller PUBLIC $<$<CONFIG:Release>:EIGEN_NO_DEBUG>)

stylet_add_test(geometric_model_test geometric_model_test.cpp stylet_controller)
stylet_add_test(tension_mapping_test tension_mapping_test.cpp stylet_controller)
stylet_add_test(bilinear_mpc_test bilinear_mpc_test.cpp stylet_controller)
stylet_add_test(bilinear_mpc_clearance_test bilinear_mpc_clearance_test.cpp stylet_controller)
stylet_add_test(tension_space_ilqr_test tension_space_ilqr_test.cpp stylet_controller)
stylet_add_test(calibration_fit_test calibration_fit_test.cpp stylet_controller)
