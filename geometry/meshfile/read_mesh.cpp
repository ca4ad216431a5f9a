#include "geometry/meshfile/read_mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <fstream>
#include <map>
#include <system_error>

namespace bondsim::geometry {
namespace {

// Triangulate polygons.  Normals are dropped before joining: an STL reader gives each
// corner its facet's normal, and vertices that differ only in normal would not join.
// Nothing here reorders corners or flips faces (no aiProcess_FlipWindingOrder,
// aiProcess_MakeLeftHanded, aiProcess_FixInfacingNormals).
constexpr unsigned kImportFlags =
    aiProcess_Triangulate | aiProcess_DropNormals | aiProcess_JoinIdenticalVertices;

class SoupBuilder {
 public:
  explicit SoupBuilder(TriangleSoup& soup) : soup_(soup) {}

  std::uint32_t vertex(const Eigen::Vector3d& p) {
    // +0.0 and -0.0 compare equal in the map; store the positive one.
    const std::array<double, 3> key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
    const auto [it, inserted] =
        index_.try_emplace(key, static_cast<std::uint32_t>(soup_.positions.size()));
    if (inserted) soup_.positions.emplace_back(key[0], key[1], key[2]);
    return it->second;
  }

 private:
  TriangleSoup& soup_;
  std::map<std::array<double, 3>, std::uint32_t> index_;
};

void add_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
              SoupBuilder& builder, TriangleSoup& soup, const std::string& where) {
  const aiMatrix4x4 to_file = parent * node.mTransformation;
  const aiMatrix3x3 linear(to_file);
  // A mirroring transform turns counter-clockwise into clockwise; undo that so the
  // soup's winding still means "outside".
  const bool mirrored = linear.Determinant() < 0.0f;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    std::vector<std::uint32_t> local(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = to_file * mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw MeshFileError(where, "vertex " + std::to_string(v) + " of mesh '" +
                                       std::string(mesh.mName.C_Str()) +
                                       "' is not a finite number, expected coordinates");
      }
      local[v] = builder.vertex(Eigen::Vector3d(p.x, p.y, p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      std::array<std::uint32_t, 3> t{local[face.mIndices[0]], local[face.mIndices[1]],
                                     local[face.mIndices[2]]};
      if (mirrored) std::swap(t[1], t[2]);
      soup.triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    add_node(scene, *node.mChildren[c], to_file, builder, soup, where);
  }
}

}  // namespace

TriangleSoup read_mesh(const std::filesystem::path& path, const ReadMeshOptions& options) {
  const std::string where = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    throw MeshFileError(where, "no such file, expected a mesh file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw MeshFileError(where, "not a regular file, expected a mesh file");
  }
  if (!std::ifstream(path, std::ios::binary).is_open()) {
    throw MeshFileError(where, "cannot be opened for reading, expected a readable mesh file");
  }
  if (std::filesystem::file_size(path, ec) == 0 && !ec) {
    throw MeshFileError(where, "empty file (0 bytes), expected a mesh");
  }

  Assimp::Importer importer;
  if (options.collada_keep_axes) importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(where, kImportFlags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw MeshFileError(where, "assimp cannot read it (" +
                                   std::string(importer.GetErrorString()) +
                                   "), expected a mesh in a format assimp reads (STL, OBJ, PLY, ...)");
  }

  TriangleSoup soup;
  soup.source = where;
  SoupBuilder builder(soup);
  add_node(*scene, *scene->mRootNode, aiMatrix4x4(), builder, soup, where);
  if (soup.triangles.empty()) {
    throw MeshFileError(where, "the file holds no triangles (" +
                                   std::to_string(scene->mNumMeshes) +
                                   " meshes), expected a triangle mesh");
  }
  return soup;
}

}  // namespace bondsim::geometry
