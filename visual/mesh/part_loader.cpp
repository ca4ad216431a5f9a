#include "visual/mesh/part_loader.h"

#include "visual/mesh/normals.h"
#include "geometry/meshfile/read_mesh.h"

namespace bondsim::visual {

LoadedPart load_part(const std::filesystem::path& file, double scale) {
  auto soup = std::make_shared<geometry::TriangleSoup>(geometry::read_mesh(file));
  LoadedPart part;
  part.mesh = shade_with_feature_angle(soup->positions, soup->triangles, scale);
  for (auto& p : soup->positions) p *= scale;
  part.soup = std::move(soup);
  return part;
}

Mesh load_part_mesh(const std::filesystem::path& file, double scale) {
  const geometry::TriangleSoup soup = geometry::read_mesh(file);
  return shade_with_feature_angle(soup.positions, soup.triangles, scale);
}

}  // namespace bondsim::visual
