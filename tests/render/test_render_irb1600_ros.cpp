// The real CAD robot: the seven ROS-Industrial IRB 1600-6/1.2 meshes from the shared
// folder (metres, ROS link frames), placed on Table 4's kinematics by
// tests/render/scripts/irb1600_ros_meshes.scn.  The frame must show every link, with
// the flange (link 6) where the script's probe projects and the wrist (link 4/5) where
// the wrist centre projects: this is what catches a wrong frame shift (ROS joint 4 sits
// 300 mm before Table 4's, the flange 65 mm past the wrist centre).  Skips when the
// shared meshes are absent; they are read in place, never copied.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "support/test_meshes.h"
#include "visual/render/renderer.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;
namespace fs = std::filesystem;

namespace {

const fs::path meshes = fs::path(BONDSIM_SHARED_DIR) / "meshes" / "abb_irb1600_6_12";
const Eigen::Vector3f magenta{0.9f, 0.0f, 0.9f};  // link 6, as the test script colours it
const Eigen::Vector3f green{0.2f, 0.8f, 0.2f};    // link 4

// Pixels of `color`'s hue within `radius` of `at`.
int hue_pixels_near(const bv::Image& image, const Eigen::Vector2d& at, int radius, const Eigen::Vector3f& color) {
  int n = 0;
  for (int y = int(at.y()) - radius; y <= int(at.y()) + radius; ++y)
    for (int x = int(at.x()) - radius; x <= int(at.x()) + radius; ++x)
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && bt::has_hue_of(image, x, y, color)) ++n;
  return n;
}

}  // namespace

class Irb1600RosMeshes : public ::testing::TestWithParam<std::vector<double>> {};

TEST_P(Irb1600RosMeshes, RendersTheRobotWithTheFlangeAtTheProbe) {
  if (!fs::is_directory(meshes)) GTEST_SKIP() << meshes << " is absent (the shared CAD meshes)";
  bv::BuildOptions build;
  build.part_dirs = {meshes};
  build.env_parts = "";  // only the shared folder, whatever the environment says
  const bv::Scene scene = bv::load_scene(BONDSIM_SOURCE_DIR "/tests/render/scripts/irb1600_ros_meshes.scn", build);
  ASSERT_EQ(scene.bodies.size(), 7u);
  for (const bv::PartFile& part : scene.parts) EXPECT_EQ(fs::path(part.path).parent_path(), meshes) << part.name;

  const std::vector<double>& degrees = GetParam();
  bv::Pose pose(6);
  for (int i = 0; i < 6; ++i) pose[i] = degrees[static_cast<std::size_t>(i)] * std::numbers::pi / 180.0;
  std::vector<Eigen::Isometry3d> frames = bv::body_frames(scene, pose);
  for (auto& f : frames) f = scene.system * f;

  bv::RenderOptions options;
  bv::Renderer renderer(scene, options);
  EXPECT_GT(renderer.triangle_count(), 10000u);  // the CAD meshes, not the project's parts
  bv::CameraOptions co;
  co.azimuth_deg = 30.0;
  co.elevation_deg = 20.0;
  const bv::Camera camera = bv::frame_camera(bv::bounding_sphere(bv::SceneBounds(scene).at(frames)), co, 640.0 / 480);
  const bv::Image image = renderer.render(frames, camera);

  // Not blank: a good part of the frame is robot, and every coloured link shows.
  int robot = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) robot += !bt::is_color(image, x, y, options.background, 2);
  EXPECT_GT(robot, 640 * 480 / 50);
  for (std::size_t b : {0u, 1u, 2u, 4u}) {  // link 6 may be hidden behind the wrist
    int n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) n += bt::has_hue_of(image, x, y, scene.bodies[b].color);
    EXPECT_GT(n, 20) << "body " << b << " barely visible";
  }

  // The flange: a camera looking at the probe point from 600 mm out along the flange's
  // axis (body 6's x) must see link 6 right there, at the image centre.  Radius 6 px:
  // the flange disc, ~60 mm across, covers ~100 px at this distance.
  const Eigen::Vector3d probe = frames[6] * scene.probes.at(0).local.translation();
  const Eigen::Vector3d out = frames[6].linear() * Eigen::Vector3d::UnitX();
  bv::CameraOptions facing;
  facing.target_mm = probe;
  facing.distance_mm = 600.0;
  facing.azimuth_deg = std::atan2(out.x(), out.z()) * 180.0 / std::numbers::pi;
  facing.elevation_deg = std::asin(std::clamp(out.y(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  const bv::Camera flange_camera = bv::frame_camera(bv::bounding_sphere(bv::SceneBounds(scene).at(frames)), facing, 640.0 / 480);
  const bv::Image flange_view = renderer.render(frames, flange_camera);
  Eigen::Vector2d px;
  ASSERT_TRUE(bt::project_to_pixel(flange_camera, 640, 480, probe, px));
  EXPECT_NEAR(px.x(), 320.0, 1e-6);  // the target is the image centre
  EXPECT_NEAR(px.y(), 240.0, 1e-6);
  EXPECT_GT(hue_pixels_near(flange_view, px, 6, magenta), 100) << "no flange at the probe";
  // And the overview: link 6 is within a few pixels of the probe's projection there,
  // unless the wrist hides it (then the pixel is link 5 or 4, not background).
  ASSERT_TRUE(bt::project_to_pixel(camera, 640, 480, probe, px));
  EXPECT_FALSE(bt::is_color(image, int(px.x()), int(px.y()), options.background, 2)) << "background at the probe";

  // The wrist housing (link 4) around the wrist centre minus 150 mm along the forearm:
  // with the wrong ROS frame shift it would sit 300 mm away.
  const Eigen::Vector3d forearm = frames[4] * Eigen::Vector3d(-150, 0, 0);
  ASSERT_TRUE(bt::project_to_pixel(camera, 640, 480, forearm, px));
  EXPECT_GT(hue_pixels_near(image, px, 4, green), 10) << "no forearm tube at " << px.transpose();
}

INSTANTIATE_TEST_SUITE_P(Poses, Irb1600RosMeshes,
                         ::testing::Values(std::vector<double>{30, 20, -20, 45, 60, 10},
                                           std::vector<double>{-60, -30, 30, -90, -45, 0},
                                           std::vector<double>{0, 0, 0, 0, 0, 0}));
