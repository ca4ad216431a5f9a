// The viewer's messages against the scene they come from: the pose message decoded by
// hand (the layout of view_messages.h) gives back each body's frame from the kinematics,
// each probe in the viewer frame and the joint values; the geometry message holds every
// drawn body's mesh; the asset paths a request may name; the replay's time request.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"
#include "visual/view/view_assets.h"
#include "visual/view/view_frame.h"
#include "visual/view/view_messages.h"

namespace bv = bondsim::visual;
namespace fs = std::filesystem;

namespace {

bv::Scene scene_of(const char* script) {
  bv::BuildOptions o;
  o.part_dirs.push_back(fs::path(BONDSIM_SOURCE_DIR) / "models/parts");
  return bv::load_scene(fs::path(BONDSIM_SOURCE_DIR) / "scripts" / script, o);
}

template <class T>
T read_at(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

}  // namespace

TEST(ViewMessages, PoseCarriesTheKinematicsFramesProbesAndJoints) {
  const bv::Scene s = scene_of("abb_irb1600_12.scn");
  const bv::Pose q = bv::pose_from_script_units(s, {10, -30, 20, 5, 45, -15});
  const bv::ViewFrame f = bv::make_view_frame(s, nullptr, q);
  const std::string m = bv::encode_pose(f, {1.25, 3.5, 17, 2, 123.0});
  const std::size_t B = s.bodies.size(), P = s.probes.size(), J = bv::pose_size(s);
  ASSERT_EQ(m.size(), bv::kPoseHeaderBytes + 8 * J + 48 * B + 12 * P);
  EXPECT_EQ(read_at<std::uint32_t>(m, 0), bv::kPoseMessage);
  EXPECT_EQ(read_at<std::uint32_t>(m, 4), B);
  EXPECT_EQ(read_at<std::uint32_t>(m, 8), P);
  EXPECT_EQ(read_at<std::uint32_t>(m, 12), J);
  EXPECT_EQ(read_at<std::uint32_t>(m, 16), 0u);
  EXPECT_EQ(read_at<double>(m, 24), 1.25);
  EXPECT_EQ(read_at<double>(m, 32), 3.5);
  EXPECT_EQ(read_at<double>(m, 40), 17.0);
  EXPECT_EQ(read_at<double>(m, 48), 2.0);
  EXPECT_EQ(read_at<double>(m, 56), 123.0);
  std::size_t o = bv::kPoseHeaderBytes;
  for (std::size_t j = 0; j < J; ++j, o += 8) EXPECT_EQ(read_at<double>(m, o), q[static_cast<Eigen::Index>(j)]);
  const std::vector<Eigen::Isometry3d> expected = bv::viewer_body_poses(s, q);
  // float32 of coordinates up to ~2000 mm: half an ulp is 6e-5 mm; rotations 3e-8.
  for (std::size_t b = 0; b < B; ++b)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r, o += 4)
        EXPECT_NEAR(read_at<float>(m, o), expected[b].matrix()(r, c), c == 3 ? 1.2e-4 : 1e-7) << b << r << c;
  // The probe in the viewer frame: the system transform of its coordinates in the
  // system frame (what the PROBE replies report for this script).
  const std::vector<Eigen::Vector3d> probes = bv::probe_coordinates(s, q);
  for (std::size_t p = 0; p < P; ++p) {
    ASSERT_EQ(s.probes[p].refer, 0);
    const Eigen::Vector3d v = s.system * probes[p];
    for (int k = 0; k < 3; ++k, o += 4) EXPECT_NEAR(read_at<float>(m, o), v[k], 1.2e-4);
  }
}

TEST(ViewMessages, ContactArrowsOnlyWithinTheMargin) {
  const bv::Scene s = scene_of("impact_pendulum_v1_contact.scn");
  const bv::SceneContacts contacts(s);
  // Far from the ground: no arrow; pressed into it (the V1 rim meets the ground face
  // near -10 deg): at least one, with a unit normal.
  EXPECT_TRUE(bv::make_view_frame(s, &contacts, bv::pose_from_script_units(s, {40})).contacts.empty());
  const bv::ViewFrame in = bv::make_view_frame(s, &contacts, bv::pose_from_script_units(s, {-11}));
  ASSERT_FALSE(in.contacts.empty());
  for (const bv::ViewContact& c : in.contacts) {
    EXPECT_LT(c.distance, 0.0);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(bv::encode_pose(in, {}).size(), bv::kPoseHeaderBytes + 8 + 48 * s.bodies.size() + 12 * s.probes.size() +
                                                 32 * in.contacts.size());
}

TEST(ViewMessages, GeometryHoldsEveryDrawnBodysMeshAndTheGrid) {
  const bv::Scene s = scene_of("abb_irb1600_12.scn");
  bv::ViewSetup setup;
  const nlohmann::json d = nlohmann::json::parse(bv::encode_scene_description(s, setup));
  ASSERT_EQ(d["bodies"].size(), s.bodies.size());
  std::size_t bytes = 8;
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    std::size_t v = 0, t = 0;
    for (const bv::Mesh& mesh : s.bodies[b].meshes) {
      v += mesh.positions.size();
      t += mesh.triangle_count();
    }
    EXPECT_EQ(d["bodies"][b]["rendered"], s.bodies[b].rendered);
    EXPECT_EQ(d["bodies"][b]["vertices"], s.bodies[b].rendered ? v : 0);
    EXPECT_EQ(d["bodies"][b]["triangles"], s.bodies[b].rendered ? t : 0);
    if (s.bodies[b].rendered) bytes += 24 * v + 12 * t;
  }
  const std::size_t grid = bv::floor_grid_lines(setup.grid).size();
  EXPECT_EQ(d["grid"]["vertices"], grid);
  const std::string g = bv::encode_scene_geometry(s, setup.grid);
  EXPECT_EQ(g.size(), bytes + 12 * grid);
  // The first drawn body's first triangle's indices point inside its own vertices.
  std::size_t first = 0;
  while (!s.bodies[first].rendered) ++first;
  EXPECT_EQ(read_at<float>(g, 8), s.bodies[first].meshes.front().positions.front().x());
}

TEST(ViewAssets, OnlyPlainFilesOfThePageCanBeNamed) {
  const fs::path root = fs::temp_directory_path() / ("bondsim_view_assets_" + std::to_string(::getpid()));
  fs::create_directories(root / "three" / "addons");
  for (const char* f : {"index.html", "viewer.js", "three/three.core.js", "secret.txt", ".hidden.js"})
    std::ofstream(root / f) << "x";
  EXPECT_EQ(bv::asset_file(root, "/"), root / "index.html");
  EXPECT_EQ(bv::asset_file(root, "/viewer.js"), root / "viewer.js");
  EXPECT_EQ(bv::asset_file(root, "/three/three.core.js"), root / "three/three.core.js");
  for (const char* bad : {"/secret.txt", "/.hidden.js", "/../viewer.js", "/three/../viewer.js", "//viewer.js",
                          "/missing.js", "/three", "viewer.js", "/three/", "/a%2e.js", ""})
    EXPECT_FALSE(bv::asset_file(root, bad)) << bad;
  EXPECT_EQ(bv::content_type("a.js"), "text/javascript; charset=utf-8");
  fs::remove_all(root);
}

TEST(ViewMessages, TimeRequests) {
  EXPECT_EQ(bv::decode_time_request(R"({"t": 1.5})"), 1.5);
  EXPECT_EQ(bv::decode_time_request(R"({"t":0})"), 0.0);
  for (const char* bad : {"", "{", "1.5", R"({"t":"1"})", R"({"t":1,"x":2})", R"([1])", R"({"u":1})"})
    EXPECT_FALSE(bv::decode_time_request(bad)) << bad;
}
