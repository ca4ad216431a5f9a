#pragma once
// A part's mesh file -> a shaded Mesh in millimetres.  Reading is geometry/meshfile's
// (assimp; it reports missing, unreadable and not-a-mesh files as MeshFileError);
// this adds the script's scale and per-vertex normals (normals.h).

#include <filesystem>

#include "visual/scene/scene.h"

namespace bondsim::visual {

// Throws bondsim::geometry::MeshFileError.
Mesh load_part_mesh(const std::filesystem::path& file, double scale);

}  // namespace bondsim::visual
