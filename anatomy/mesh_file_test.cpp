#include "anatomy/mesh_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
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

TEST(MeshFile, AnObjWhoseMaterialFileIsAFifoIsReadWithoutWaitingOnIt) {
  const auto dir = std::filesystem::temp_directory_path() / "stylet_mesh_file_test_fifo";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ASSERT_EQ(mkfifo((dir / "pipe.mtl").c_str(), 0600), 0);
  std::ofstream(dir / "tetra.obj") << "mtllib pipe.mtl\nv 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\n"
                                      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  // Opening the FIFO would block this test for ever; the material is skipped instead.
  const TriangleMesh mesh = readMeshFile((dir / "tetra.obj").string());
  EXPECT_EQ(mesh.triangles.size(), 4u);
  std::filesystem::remove_all(dir);
}

TEST(MeshFile, AMeshOverTheBudgetIsRefusedFromItsHeaderBeforeItIsParsed) {
  const auto ply =
      writeFile("huge.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 2000000\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(meshFileBudgetProblem(ply.string()).find("states 2000000 triangles"), std::string::npos)
      << meshFileBudgetProblem(ply.string());
  EXPECT_THROW(readMeshFile(ply.string()), MeshFileError);
  // A binary STL's count, in its header.
  std::string stl(84, '\0');
  const std::uint32_t count = 2000000;
  std::memcpy(stl.data() + 80, &count, 4);
  const auto binary = writeFile("huge.stl", stl);
  EXPECT_NE(meshFileBudgetProblem(binary.string()).find("2000000"), std::string::npos);
  // An OBJ's face lines, counted.
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (std::uint64_t f = 0; f <= kMaxMeshTriangles; ++f) obj += "f 1 2 3\n";
  const auto faces = writeFile("huge.obj", obj);
  EXPECT_NE(meshFileBudgetProblem(faces.string()).find("more than a mesh may have"), std::string::npos);
  EXPECT_NE(meshFileBudgetProblem("/dev/zero").find("not a regular file"), std::string::npos);
  for (const auto& file : {ply, binary, faces}) std::filesystem::remove(file);
}

}  // namespace
}  // namespace stylet
