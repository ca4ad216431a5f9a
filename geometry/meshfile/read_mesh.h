#pragma once
// Reading a triangle mesh from any file format assimp reads (binary or ASCII STL, OBJ,
// PLY, ...).  Every mesh of the file's scene is taken, placed by its node transforms,
// and merged into one soup; polygons are triangulated.  Triangle winding is kept as the
// file has it (only a node transform that mirrors flips it back, so outside stays
// outside).  Vertices at bit-identical positions are welded into one, whatever their
// normals, so that a closed surface comes back with shared edges (STL stores every
// triangle's corners separately).

#include <filesystem>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::geometry {

struct ReadMeshOptions {
  // assimp turns a COLLADA file whose <up_axis> is Z_UP (or X_UP) into Y-up coordinates
  // by default; robot descriptions (URDF, ROS) take the file's own axes as they stand.
  bool collada_keep_axes = false;
};

// Throws MeshFileError naming the file when it is missing, unreadable, not a format
// assimp reads, or holds no triangles.
TriangleSoup read_mesh(const std::filesystem::path& path, const ReadMeshOptions& options = {});

}  // namespace bondsim::geometry
