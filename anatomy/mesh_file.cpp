#include "anatomy/mesh_file.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/stat.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

// Assimp opens the files a mesh names beside it (an OBJ's mtllib, textures) itself: one that is a FIFO
// would block the reader for ever, deaf to SIGTERM. Only regular files are opened.
class RegularFilesOnly final : public Assimp::DefaultIOSystem {
 public:
  bool Exists(const char* file) const override { return regularInputFileProblem(file).empty(); }
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    if (!regularInputFileProblem(file).empty()) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }
};

std::string count(std::uint64_t n) { return std::to_string(n); }

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

// The triangles (or vertices) the file states before it is parsed: a PLY's header, a binary STL's count,
// an OBJ's face lines (a quick count of lines; a face of more corners is several triangles, so this is a
// lower bound). 0 for a format that states none.
std::uint64_t statedTriangles(const std::string& path, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  const std::string extension = lowerExtension(path);
  if (extension == ".obj") {
    std::uint64_t faces = 0;
    for (std::string line; std::getline(in, line);)
      if (line.size() > 1 && line[0] == 'f' && std::isspace(static_cast<unsigned char>(line[1]))) ++faces;
    return faces;
  }
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) == 0) {
    // "element face N" and "element vertex N": a face needs vertices, so the larger bounds the work.
    std::istringstream lines(head);
    std::uint64_t largest = 0;
    for (std::string line; std::getline(lines, line) && line.rfind("end_header", 0) != 0;) {
      std::istringstream words(line);
      std::string element, kind;
      unsigned long long n = 0;
      if (words >> element >> kind >> n && element == "element")
        largest = std::max<std::uint64_t>(largest, n);
    }
    return largest;
  }
  if (extension == ".stl" && head.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, 4);
    // Binary (80 bytes, the count, 50 bytes a triangle); an ASCII STL begins with "solid" and is bounded
    // by its bytes, some 250 a triangle.
    if (head.rfind("solid", 0) != 0 || bytes == 84 + 50ull * n)
      return std::max<std::uint64_t>(n, (bytes - 84) / 50);
  }
  return 0;
}

}  // namespace

std::string meshFileBudgetProblem(const std::string& path) {
  if (const std::string problem = regularInputFileProblem(path); !problem.empty()) return problem;
  struct stat info {};
  stat(path.c_str(), &info);
  const auto bytes = static_cast<std::uint64_t>(info.st_size);
  if (bytes > kMaxMeshFileBytes)
    return "is " + count(bytes) + " bytes, more than a mesh may be (" + count(kMaxMeshFileBytes) + ")";
  if (const std::uint64_t stated = statedTriangles(path, bytes); stated > kMaxMeshTriangles)
    return "states " + count(stated) + " triangles or vertices, more than a mesh may have (" +
           count(kMaxMeshTriangles) + ")";
  return {};
}

TriangleMesh readMeshFile(const std::string& path) {
  if (const std::string problem = meshFileBudgetProblem(path); !problem.empty())
    throw MeshFileError(path + ": " + problem);
  Assimp::Importer importer;
  importer.SetIOHandler(new RegularFilesOnly);  // the importer owns it
  // Identical vertices joined, so a closed STL (which repeats each vertex per triangle) is closed here too.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const std::string reason = importer.GetErrorString();
    throw MeshFileError(path + ": not a mesh file Assimp reads (" +
                        (reason.empty() ? std::string("no reader knows this format") : reason) + ")");
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& part = *scene->mMeshes[m];
    const auto offset = static_cast<std::uint32_t>(mesh.vertices_mm.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v)
      mesh.vertices_mm.emplace_back(part.mVertices[v].x, part.mVertices[v].y, part.mVertices[v].z);
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed file: not surface
      mesh.triangles.push_back(
          {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
    if (mesh.triangles.size() > kMaxMeshTriangles)  // a format whose header states no count
      throw MeshFileError(path + ": more than " + count(kMaxMeshTriangles) + " triangles");
  }
  if (mesh.triangles.empty()) throw MeshFileError(path + ": the file has no triangles");
  return mesh;
}

}  // namespace stylet
