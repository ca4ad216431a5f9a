#include "visual/mesh/part_loader.h"

#include "visual/mesh/normals.h"
#include "geometry/meshfile/read_mesh.h"

namespace bondsim::visual {

Mesh load_part_mesh(const std::filesystem::path& file, double scale) {
  const geometry::TriangleSoup soup = geometry::read_mesh(file);
  return shade_with_feature_angle(soup.positions, soup.triangles, scale);
}

}  // namespace bondsim::visual
