# Organs at risk as geometry: signed distances, the needle's clearance, the template's holes. Pure geometry
# (Eigen). Meshes (FCL's distance tree, Assimp's files) are a library of their own, which the host reaches
# through stylet-mesh.so only when a scenario has a mesh: FCL and Assimp cost every start of a process ~8 ms.
find_package(fcl 0.7 REQUIRED CONFIG)
find_package(assimp REQUIRED CONFIG)

add_library(stylet_anatomy STATIC
  triangle_mesh.cpp
  convex_organs.cpp
  organ_at_risk.cpp
  anatomy_scene.cpp
  insertion_template.cpp
  organ_surface.cpp
  contour_lines.cpp
  organ_outline.cpp)
target_include_directories(stylet_anatomy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylet_anatomy PUBLIC Eigen3::Eigen PRIVATE stylet_warnings)
target_compile_definitions(stylet_anatomy PUBLIC $<$<CONFIG:Release>:EIGEN_NO_DEBUG>)

add_library(stylet_anatomy_mesh STATIC mesh_organ.cpp mesh_file.cpp)
target_link_libraries(stylet_anatomy_mesh PUBLIC stylet_anatomy PRIVATE fcl assimp::assimp stylet_regular_input_file stylet_warnings)

stylet_add_test(organ_geometry_test organ_geometry_test.cpp stylet_anatomy_mesh)
stylet_add_test(insertion_template_test insertion_template_test.cpp stylet_anatomy)
stylet_add_test(mesh_file_test mesh_file_test.cpp stylet_anatomy_mesh)
stylet_add_test(organ_surface_test organ_surface_test.cpp stylet_anatomy)
stylet_add_test(contour_lines_test contour_lines_test.cpp stylet_anatomy)
stylet_add_test(organ_outline_test organ_outline_test.cpp stylet_anatomy)
