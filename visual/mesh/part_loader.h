#pragma once
// A part's mesh file -> a shaded Mesh in millimetres.  Reading is geometry/meshfile's
// (assimp; it reports missing, unreadable and not-a-mesh files as MeshFileError);
// this adds the script's scale and per-vertex normals (normals.h).

#include <filesystem>
#include <memory>

#include "geometry/meshfile/triangle_soup.h"

#include "visual/scene/scene.h"

namespace bondsim::visual {

struct LoadedPart {
  Mesh mesh;  // shaded, for drawing
  // The file's triangles scaled to mm (double), for the contact queries.
  std::shared_ptr<const geometry::TriangleSoup> soup;
};

// Both from one reading of the file.  Throws bondsim::geometry::MeshFileError.
LoadedPart load_part(const std::filesystem::path& file, double scale);

// Throws bondsim::geometry::MeshFileError.
Mesh load_part_mesh(const std::filesystem::path& file, double scale);

}  // namespace bondsim::visual
