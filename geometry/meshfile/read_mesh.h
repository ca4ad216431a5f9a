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

// Throws MeshFileError naming the file when it is missing, unreadable, not a format
// assimp reads, or holds no triangles.
TriangleSoup read_mesh(const std::filesystem::path& path);

}  // namespace bondsim::geometry
