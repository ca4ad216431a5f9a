#pragma once
// The plain mesh that leaves a mesh file: positions and triangles, no normals, no
// materials.  Both the visualizer (which adds normals for shading) and the engine
// (which integrates mass properties over it) start from this.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // Core, and cross() for the users of a soup

namespace bondsim::geometry {

struct TriangleSoup {
  // In the file's own units (the project's parts are in millimetres).
  std::vector<Eigen::Vector3d> positions;
  // Indices into positions; the order a, b, c is counter-clockwise seen from outside
  // (the right-hand normal (b - a) x (c - a) points out of the solid).
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Where the soup came from (a file path, or a generator's part name), for messages.
  std::string source;

  std::size_t triangle_count() const { return triangles.size(); }
};

// Any problem reading or writing a mesh file.  what() is the full printable text,
// "PATH: error: <what was found>, expected <what>".
class MeshFileError : public std::runtime_error {
 public:
  MeshFileError(const std::string& path, const std::string& message)
      : std::runtime_error(path + ": error: " + message), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace bondsim::geometry
