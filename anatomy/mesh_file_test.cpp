#include "anatomy/mesh_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "anatomy/organ_geometry.hpp"

namespace stylet {
namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("stylet_mesh_file_test_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(MeshFile, AnObjTetrahedronIsReadAsAClosedSurface) {
  const auto path = writeFile("tetra.obj",
                              "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\n"
                              "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const TriangleMesh mesh = readMeshFile(path.string());
  EXPECT_EQ(mesh.vertices_mm.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(meshProblem(mesh), "");
  EXPECT_NEAR(makeMeshOrgan(mesh)->toPoint({-2, 1, 1}).distance_mm, 2.0, 1e-9);
  std::filesystem::remove(path);
}

TEST(MeshFile, AFileThatIsNotAMeshIsRefusedNamingIt) {
  const auto path = writeFile("not_a_mesh.stl", "this is not a mesh\n");
  try {
    readMeshFile(path.string());
    FAIL() << "no error";
  } catch (const MeshFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stylet
