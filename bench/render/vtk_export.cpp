#include "bench/render/vtk_export.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "geometry/meshfile/write_stl.h"

namespace bondsim::bench {

void export_for_vtk(const std::filesystem::path& dir, const visual::Scene& scene,
                    std::span<const visual::BodyPoses> frames, const visual::Camera& camera,
                    const visual::RenderOptions& options) {
  std::filesystem::create_directories(dir);
  nlohmann::json j;
  j["width"] = options.width;
  j["height"] = options.height;
  j["samples"] = visual::multisample_count(options);
  j["cull_back_faces"] = options.cull_back_faces;
  j["background"] = {options.background.x(), options.background.y(), options.background.z()};
  j["camera"] = {{"eye", {camera.eye.x(), camera.eye.y(), camera.eye.z()}},
                 {"target", {camera.target.x(), camera.target.y(), camera.target.z()}},
                 {"up", {camera.up.x(), camera.up.y(), camera.up.z()}},
                 {"fov_y_deg", camera.fov_y_deg},
                 {"near_mm", camera.near_mm},
                 {"far_mm", camera.far_mm}};
  std::vector<std::size_t> drawn;
  j["bodies"] = nlohmann::json::array();
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const visual::Body& body = scene.bodies[b];
    if (!body.rendered) continue;
    geometry::TriangleSoup soup;
    for (const visual::Mesh& mesh : body.meshes) {
      const auto base = static_cast<std::uint32_t>(soup.positions.size());
      for (const Eigen::Vector3f& p : mesh.positions) soup.positions.push_back(p.cast<double>());
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        soup.triangles.push_back({base + mesh.indices[i], base + mesh.indices[i + 1], base + mesh.indices[i + 2]});
    }
    const std::string stl = "body_" + std::to_string(b) + ".stl";
    geometry::write_binary_stl(dir / stl, soup, body.name);
    const Eigen::Vector3f c = body.color.cwiseMax(0.0f).cwiseMin(1.0f);
    j["bodies"].push_back({{"index", b}, {"name", body.name}, {"stl", stl}, {"color", {c.x(), c.y(), c.z()}}});
    drawn.push_back(b);
  }
  j["frames"] = frames.size();
  std::ofstream json(dir / "scene.json");
  json << j.dump(2) << '\n';

  std::ofstream poses(dir / "poses.f64", std::ios::binary);
  for (const visual::BodyPoses& frame : frames)
    for (const std::size_t b : drawn) {
      const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = frame[b].matrix();
      poses.write(reinterpret_cast<const char*>(m.data()), sizeof(double) * 16);
    }
  if (!json || !poses) throw std::runtime_error("cannot write the VTK export in " + dir.string());
}

}  // namespace bondsim::bench
