#include "visual/view/view_messages.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "visual/scene/kinematics.h"

namespace bondsim::visual {

static_assert(std::endian::native == std::endian::little, "the viewer's messages are little-endian");

namespace {

using nlohmann::json;

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

void put_f32(std::string& out, double value) { put(out, static_cast<float>(value)); }

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec3f(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }

std::size_t vertex_count(const Body& b) {
  std::size_t n = 0;
  for (const Mesh& m : b.meshes) n += m.positions.size();
  return n;
}

std::size_t triangle_count(const Body& b) {
  std::size_t n = 0;
  for (const Mesh& m : b.meshes) n += m.triangle_count();
  return n;
}

}  // namespace

std::string encode_scene_description(const Scene& scene, const ViewSetup& setup) {
  json bodies = json::array();
  for (const Body& b : scene.bodies) {
    // Bodies without a Render statement are not drawn (as by the renderer): no geometry.
    bodies.push_back({{"name", b.name},
                      {"color", vec3f(b.color)},
                      {"rendered", b.rendered},
                      {"vertices", b.rendered ? vertex_count(b) : 0},
                      {"triangles", b.rendered ? triangle_count(b) : 0}});
  }
  json probes = json::array();
  for (const Probe& p : scene.probes) probes.push_back(p.name);
  json contacts = json::array();
  for (const ContactPair& c : scene.contacts) contacts.push_back(c.name);
  json camera = {{"azimuth", setup.camera.azimuth_deg},
                 {"elevation", setup.camera.elevation_deg},
                 {"fov", setup.camera.fov_y_deg},
                 {"distance", nullptr},
                 {"target", nullptr}};
  if (setup.camera.distance_mm) camera["distance"] = *setup.camera.distance_mm;
  if (setup.camera.target_mm) camera["target"] = vec3(*setup.camera.target_mm);
  json d = {{"type", "scene"},
            {"mode", setup.mode == ViewMode::Live ? "live" : "replay"},
            {"system", scene.system_name},
            {"source", scene.source_file},
            {"joints", pose_size(scene)},  // the values of a pose: the independent joints
            {"bodies", bodies},
            {"probes", probes},
            {"contacts", contacts},
            {"framing", {{"center", vec3(setup.framing.center)}, {"radius", setup.framing.radius}}},
            {"grid", {{"shown", setup.show_grid},
                      {"vertices", floor_grid_lines(setup.grid).size()},
                      {"color", vec3f(setup.grid.color)}}},
            {"background", vec3f(setup.background)},
            {"camera", camera},
            {"replay", {{"begin", setup.t_begin}, {"end", setup.t_end}}}};
  return d.dump();
}

std::string encode_scene_geometry(const Scene& scene, const FloorGrid& grid) {
  std::string out;
  put(out, kGeometryMessage);
  put(out, static_cast<std::uint32_t>(scene.bodies.size()));
  for (const Body& b : scene.bodies) {
    if (!b.rendered) continue;
    for (const Mesh& m : b.meshes)
      for (const Eigen::Vector3f& p : m.positions) out.append(reinterpret_cast<const char*>(p.data()), 12);
    for (const Mesh& m : b.meshes)
      for (const Eigen::Vector3f& n : m.normals) out.append(reinterpret_cast<const char*>(n.data()), 12);
    // One index buffer per body: each mesh's indices shifted past the meshes before it.
    std::uint32_t base = 0;
    for (const Mesh& m : b.meshes) {
      for (const std::uint32_t i : m.indices) put(out, base + i);
      base += static_cast<std::uint32_t>(m.positions.size());
    }
  }
  for (const Eigen::Vector3f& v : floor_grid_lines(grid)) out.append(reinterpret_cast<const char*>(v.data()), 12);
  return out;
}

std::string encode_pose(const ViewFrame& frame, const PoseStamp& stamp) {
  std::string out;
  out.reserve(kPoseHeaderBytes + 8 * static_cast<std::size_t>(frame.pose.size()) + 48 * frame.bodies.size() +
              12 * frame.probes.size() + 32 * frame.contacts.size());
  put(out, kPoseMessage);
  put(out, static_cast<std::uint32_t>(frame.bodies.size()));
  put(out, static_cast<std::uint32_t>(frame.probes.size()));
  put(out, static_cast<std::uint32_t>(frame.pose.size()));
  put(out, static_cast<std::uint32_t>(frame.contacts.size()));
  put(out, std::uint32_t{0});
  put(out, stamp.t);
  put(out, stamp.real_time_factor);
  put(out, stamp.states);
  put(out, stamp.session);
  put(out, stamp.published_ms);
  for (Eigen::Index j = 0; j < frame.pose.size(); ++j) put(out, frame.pose[j]);
  for (const Eigen::Isometry3d& b : frame.bodies) {
    // Column-major 3x4: the rotation's columns, then the translation.
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) put_f32(out, b.matrix()(r, c));
  }
  for (const Eigen::Vector3d& p : frame.probes)
    for (int k = 0; k < 3; ++k) put_f32(out, p[k]);
  for (const ViewContact& c : frame.contacts) {
    put_f32(out, static_cast<double>(c.pair));
    for (int k = 0; k < 3; ++k) put_f32(out, c.point[k]);
    for (int k = 0; k < 3; ++k) put_f32(out, c.normal[k]);
    put_f32(out, c.distance);
  }
  return out;
}

std::optional<double> decode_time_request(std::string_view text) {
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.size() != 1 || !j.contains("t") || !j["t"].is_number()) return std::nullopt;
  const double t = j["t"].get<double>();
  if (!std::isfinite(t)) return std::nullopt;
  return t;
}

}  // namespace bondsim::visual
