# Organs at risk as geometry (Eigen; meshes through FCL): signed distances, the needle's clearance, the
# template's holes. Pure geometry like controller/, which builds on it; mesh files in a library of their own.
find_package(fcl 0.7 REQUIRED CONFIG)
find_package(assimp REQUIRED CONFIG)

add_library(stylet_anatomy STATIC
  triangle_mesh.cpp
  convex_organs.cpp
  mesh_organ.cpp
  organ_at_risk.cpp
  anatomy_scene.cpp
  insertion_template.cpp)
target_include_directories(stylet_anatomy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_anatomy PUBLIC Eigen3::Eigen PRIVATE fcl stylet_warnings)
target_compile_definitions(stylet_anatomy PUBLIC $<$<CONFIG:Release>:EIGEN_NO_DEBUG>)

add_library(stylet_anatomy_files STATIC mesh_file.cpp)
target_link_libraries(stylet_anatomy_files PUBLIC stylet_anatomy PRIVATE assimp::assimp stylet_warnings)

stylet_add_test(organ_geometry_test organ_geometry_test.cpp stylet_anatomy)
stylet_add_test(insertion_template_test insertion_template_test.cpp stylet_anatomy)
stylet_add_test(mesh_file_test mesh_file_test.cpp stylet_anatomy_files)
