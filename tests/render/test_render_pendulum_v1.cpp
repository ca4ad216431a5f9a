// A frame of the paper's V1 pendulum (scripts/impact_pendulum_v1.scn, Table 1) at a
// known pose: each body's colour lies where the independent projection of its
// geometry says, background elsewhere.  The points are taken from Table 1's numbers
// (rod axis, base plate, ground slab), moved by poses computed here from the script's
// meaning (system euler -90 0 0: model x down, y right; joint 1 about z), not from the
// scene's kinematics; the pose check against kinematics is a separate assertion.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_meshes.h"
#include "visual/render/renderer.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;

namespace {

const Eigen::Vector3f red{0.91f, 0.0f, 0.0f};   // Render Impact_Pendulum color 0.91 0 0
const Eigen::Vector3f teal{0.0f, 0.6f, 0.6f};   // Render Impact_Pendulum#1 color 0.0 0.6 0.6
constexpr double q_deg = -5.0;                   // 5 degrees below horizontal, falling

// Viewer frame from the model frame: x_model = -y_viewer, y_model = x_viewer.
Eigen::Isometry3d system_frame() {
  Eigen::Isometry3d s = Eigen::Isometry3d::Identity();
  s.linear() << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  return s;
}

std::vector<Eigen::Isometry3d> expected_poses() {
  const double q = q_deg * std::numbers::pi / 180.0;
  Eigen::Isometry3d rod = system_frame();
  Eigen::Matrix3d rz;
  rz << std::cos(q), -std::sin(q), 0, std::sin(q), std::cos(q), 0, 0, 0, 1;
  rod.linear() = rod.linear() * rz;
  return {system_frame(), rod};
}

class PendulumV1 : public ::testing::TestWithParam<std::pair<double, double>> {
 protected:
  static void SetUpTestSuite() {
    scene_ = new bv::Scene(bv::load_scene(BONDSIM_SOURCE_DIR "/scripts/impact_pendulum_v1.scn"));
  }
  static void TearDownTestSuite() { delete scene_; }
  static bv::Scene* scene_;
};
bv::Scene* PendulumV1::scene_ = nullptr;

}  // namespace

TEST_P(PendulumV1, BodiesAreWhereTheirGeometryProjects) {
  const auto [azimuth, elevation] = GetParam();
  const bv::Scene& scene = *scene_;
  const std::vector<Eigen::Isometry3d> poses = expected_poses();
  // The renderer is fed the scene's own kinematics; they must agree with ours.
  bv::Pose pose(1);
  pose[0] = q_deg * std::numbers::pi / 180.0;
  std::vector<Eigen::Isometry3d> frames = bv::body_frames(scene, pose);
  for (std::size_t b = 0; b < frames.size(); ++b) {
    frames[b] = scene.system * frames[b];
    ASSERT_TRUE(frames[b].isApprox(poses[b], 1e-12)) << "body " << b;
  }

  bv::RenderOptions options;  // 640x480, 4x AA, per-vertex lighting: the defaults
  bv::Renderer renderer(scene, options);
  bv::CameraOptions camera_options;
  camera_options.azimuth_deg = azimuth;
  camera_options.elevation_deg = elevation;
  const bv::Camera camera =
      bv::frame_camera(bv::bounding_sphere(bv::SceneBounds(scene).at(frames)), camera_options, 640.0 / 480.0);
  const bv::Image image = renderer.render(frames, camera);

  struct Point {
    const char* what;
    std::size_t body;
    Eigen::Vector3d local;  // in the body's frame (Table 1 coordinates, mm)
    Eigen::Vector3f color;
  };
  // Interior points of convex pieces project inside their silhouettes; these are not
  // hidden by another body from either camera.
  const std::vector<Point> points = {
      {"rod axis at 200 mm", 1, {0, 200, 0}, teal},
      {"rod axis at 500 mm", 1, {0, 500, 0}, teal},
      {"rod axis at 800 mm", 1, {0, 800, 0}, teal},
      {"rod near the probe", 1, {0, 990, 0}, teal},
      {"front base plate (T0000170), away from the hub", 0, {-20, 0, 15}, red},
      {"ground slab front face (T0000174)", 0, {198, 250, 500}, red},
      {"ground slab middle", 0, {198.6, 500, 250}, red},
  };
  for (const Point& p : points) {
    Eigen::Vector2d px;
    ASSERT_TRUE(bt::project_to_pixel(camera, 640, 480, poses[p.body] * p.local, px)) << p.what;
    const int x = int(std::floor(px.x())), y = int(std::floor(px.y()));
    ASSERT_TRUE(x >= 0 && x < 640 && y >= 0 && y < 480) << p.what;
    const auto c = image.pixel(x, y);
    EXPECT_TRUE(bt::has_hue_of(image, x, y, p.color))
        << p.what << " at pixel " << x << "," << y << ": rgb " << int(c[0]) << "," << int(c[1]) << "," << int(c[2]);
  }

  // Background: the corners, and points in empty space above the rod and the ground.
  for (const auto& [x, y] : {std::pair{0, 0}, {639, 0}, {0, 479}, {639, 479}})
    EXPECT_TRUE(bt::is_color(image, x, y, options.background)) << x << "," << y;
  for (const Eigen::Vector3d& model : {Eigen::Vector3d(-300, 500, 0), Eigen::Vector3d(-150, 900, 0)}) {
    Eigen::Vector2d px;
    ASSERT_TRUE(bt::project_to_pixel(camera, 640, 480, system_frame() * model, px));
    EXPECT_TRUE(bt::is_color(image, int(px.x()), int(px.y()), options.background)) << model.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(PaperViewAndOblique, PendulumV1,
                         ::testing::Values(std::pair{0.0, 0.0}, std::pair{20.0, 25.0}, std::pair{-35.0, 40.0}));
