#include "anatomy/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace stylet {

TriangleMesh readMeshFile(const std::string& path) {
  Assimp::Importer importer;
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
  }
  if (mesh.triangles.empty()) throw MeshFileError(path + ": the file has no triangles");
  return mesh;
}

}  // namespace stylet
