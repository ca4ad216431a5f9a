#pragma once
// Writing a binary STL file: the format the project's parts ship in.  The file is
// written next to its destination under a temporary name and renamed into place, so a
// reader never sees half a file and a failed write leaves the old file intact.  The
// bytes depend only on the soup and the name (little-endian, facet normals computed
// from the single-precision corners), so the same soup always gives the same file.

#include <filesystem>
#include <string>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::geometry {

// `name` goes in the 80-byte header (truncated to fit); the header never starts with
// "solid", which would make readers take the file for ASCII STL.  Throws MeshFileError.
void write_binary_stl(const std::filesystem::path& path, const TriangleSoup& soup,
                      const std::string& name);

}  // namespace bondsim::geometry
