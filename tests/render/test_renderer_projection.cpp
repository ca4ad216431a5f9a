// The renderer draws each body where the camera model says, in the body's colour, over
// the background (visual/render/renderer.h).  The expected pixel positions come from
// an independent pinhole projection (support/test_meshes.h), not the renderer's
// matrices.  Scenes are built in code, so this test does not depend on the parser.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "support/test_meshes.h"
#include "visual/render/renderer.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;

namespace {

const Eigen::Vector3f red{0.91f, 0.0f, 0.0f};
const Eigen::Vector3f teal{0.0f, 0.6f, 0.6f};

// Body 0: a red 400 x 100 x 400 slab; body 1: a teal 60 x 60 x 600 bar on a joint.
bv::Scene two_body_scene() {
  bv::Scene scene;
  scene.system_name = "TwoBoxes";
  scene.joints.resize(1);
  scene.bodies.resize(2);
  scene.bodies[0].name = "TwoBoxes";
  scene.bodies[0].meshes.push_back(bt::box_mesh({-200, -100, -200}, {200, 0, 200}));
  scene.bodies[0].color = red;
  scene.bodies[0].rendered = true;
  scene.bodies[1].index = 1;
  scene.bodies[1].name = "TwoBoxes#1";
  scene.bodies[1].meshes.push_back(bt::box_mesh({-30, 0, -30}, {30, 600, 30}));
  scene.bodies[1].color = teal;
  scene.bodies[1].rendered = true;
  return scene;
}

std::vector<Eigen::Isometry3d> poses(double bar_angle_rad) {
  std::vector<Eigen::Isometry3d> p(2, Eigen::Isometry3d::Identity());
  p[1].rotate(Eigen::AngleAxisd(bar_angle_rad, Eigen::Vector3d::UnitZ()));
  return p;
}

bv::Camera oblique_camera(const bv::Scene& scene, const std::vector<Eigen::Isometry3d>& p, int w, int h) {
  bv::CameraOptions options;
  options.azimuth_deg = 30.0;
  options.elevation_deg = 25.0;
  const bv::SceneBounds bounds(scene);
  return bv::frame_camera(bv::bounding_sphere(bounds.at(p)), options, double(w) / h);
}

struct Probe {
  Eigen::Vector3d point;  // on a face visible from the oblique camera
  Eigen::Vector3f color;
};

}  // namespace

// Anti-aliasing modes: none, post-process, 4x multisampling.
struct AntiAliasingMode {
  bv::AntiAliasing aa;
  int samples;
};

class RendererProjection : public ::testing::TestWithParam<std::tuple<AntiAliasingMode, bv::Lighting>> {};

TEST_P(RendererProjection, BodiesAppearWhereTheirProjectionsFall) {
  const auto [aa, lighting] = GetParam();
  const bv::Scene scene = two_body_scene();
  const double angle = -30.0 * std::numbers::pi / 180.0;  // the bar leans toward +x
  const std::vector<Eigen::Isometry3d> p = poses(angle);
  bv::RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.anti_aliasing = aa.aa;
  options.samples = aa.samples;
  options.lighting = lighting;
  bv::Renderer renderer(scene, options);
  const bv::Camera camera = oblique_camera(scene, p, options.width, options.height);
  const bv::Image image = renderer.render(p, camera);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);

  // Points on faces the camera (above, to the +x and +z side) sees: the slab's top and
  // its +z side, and the bar's +z face along its length (moved by the joint).
  const Eigen::Vector3d bar_dir(-std::sin(angle), std::cos(angle), 0.0);
  const std::vector<Probe> probes = {
      {{-120, 0, 120}, red}, {{150, 0, -150}, red}, {{0, -50, 200}, red}, {{100, -50, 200}, red},
      {bar_dir * 200 + Eigen::Vector3d(0, 0, 30), teal},
      {bar_dir * 400 + Eigen::Vector3d(0, 0, 30), teal},
      {bar_dir * 560 + Eigen::Vector3d(0, 0, 30), teal},
  };
  for (const Probe& probe : probes) {
    Eigen::Vector2d px;
    ASSERT_TRUE(bt::project_to_pixel(camera, image.width, image.height, probe.point, px));
    const int x = int(std::floor(px.x())), y = int(std::floor(px.y()));
    ASSERT_TRUE(x >= 0 && x < image.width && y >= 0 && y < image.height) << probe.point.transpose();
    const auto c = image.pixel(x, y);
    EXPECT_TRUE(bt::has_hue_of(image, x, y, probe.color))
        << "at " << probe.point.transpose() << " -> pixel " << x << "," << y << " rgb " << int(c[0]) << ","
        << int(c[1]) << "," << int(c[2]);
  }

  // Points in empty space beside the scene, and the corners, show the background.
  const std::vector<Eigen::Vector3d> empty = {{-190, 500, 0}, {190, -20, -600}};
  for (const Eigen::Vector3d& q : empty) {
    Eigen::Vector2d px;
    ASSERT_TRUE(bt::project_to_pixel(camera, image.width, image.height, q, px));
    EXPECT_TRUE(bt::is_color(image, int(px.x()), int(px.y()), options.background)) << q.transpose();
  }
  for (const auto& [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}})
    EXPECT_TRUE(bt::is_color(image, x, y, options.background)) << x << "," << y;
}

INSTANTIATE_TEST_SUITE_P(AntiAliasingAndLighting, RendererProjection,
                         ::testing::Combine(::testing::Values(AntiAliasingMode{bv::AntiAliasing::None, 1},
                                                              AntiAliasingMode{bv::AntiAliasing::PostProcess, 1},
                                                              AntiAliasingMode{bv::AntiAliasing::Multisample, 4}),
                                            ::testing::Values(bv::Lighting::PerVertex, bv::Lighting::PerPixel)));

TEST(Renderer, EachBodyCoversItsProjectedSilhouette) {
  // Not blank, and the right amount of each colour: a box's silhouette is the convex
  // hull of its projected corners (an independent area).  Pixels on a silhouette's
  // boundary may go either way (anti-aliasing, hue threshold), so a count may differ
  // from the area by up to the perimeter in pixels; the bar hides part of the slab, at
  // most its own silhouette.
  const bv::Scene scene = two_body_scene();
  const auto p = poses(0.3);
  bv::RenderOptions options;
  options.width = 200;
  options.height = 150;
  bv::Renderer renderer(scene, options);
  const bv::Camera camera = oblique_camera(scene, p, 200, 150);
  const bv::Image image = renderer.render(p, camera);
  int reds = 0, teals = 0, background = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      reds += bt::has_hue_of(image, x, y, red);
      teals += bt::has_hue_of(image, x, y, teal);
      background += bt::is_color(image, x, y, options.background, 0);
    }
  const auto silhouette = [&](std::size_t body) {
    Eigen::AlignedBox3d box;
    for (const auto& v : scene.bodies[body].meshes[0].positions) box.extend(v.cast<double>());
    std::vector<Eigen::Vector2d> corners;
    for (int c = 0; c < 8; ++c) {
      Eigen::Vector2d px;
      EXPECT_TRUE(bt::project_to_pixel(camera, 200, 150, p[body] * box.corner(Eigen::AlignedBox3d::CornerType(c)), px));
      corners.push_back(px);
    }
    return bt::convex_silhouette(corners);
  };
  const bt::Silhouette slab = silhouette(0), bar = silhouette(1);
  EXPECT_NEAR(teals, bar.area, bar.perimeter);
  EXPECT_GE(reds, slab.area - bar.area - slab.perimeter);
  EXPECT_LE(reds, slab.area + slab.perimeter);
  EXPECT_NEAR(background, image.width * image.height - slab.area - bar.area, slab.perimeter + bar.perimeter + bar.area);
  EXPECT_EQ(renderer.triangle_count(), 24u);
}

TEST(Renderer, BodiesWithoutRenderStatementAreNotDrawn) {
  bv::Scene scene = two_body_scene();
  scene.bodies[1].rendered = false;
  const auto p = poses(0.0);
  bv::RenderOptions options;
  options.width = 160;
  options.height = 120;
  bv::Renderer renderer(scene, options);
  const bv::Image image = renderer.render(p, oblique_camera(two_body_scene(), p, 160, 120));
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ASSERT_FALSE(bt::has_hue_of(image, x, y, teal)) << x << "," << y;
  EXPECT_EQ(renderer.triangle_count(), 12u);
}

TEST(Renderer, CullingDoesNotChangeAClosedMeshesPicture) {
  // Back faces of a closed, outward-wound mesh are always hidden behind front faces,
  // so culling them must not change a single pixel.
  const bv::Scene scene = two_body_scene();
  const auto p = poses(0.5);
  for (const bv::Lighting lighting : {bv::Lighting::PerVertex, bv::Lighting::PerPixel}) {
    bv::RenderOptions culled, unculled;
    culled.lighting = unculled.lighting = lighting;
    culled.width = unculled.width = 160;
    culled.height = unculled.height = 120;
    unculled.cull_back_faces = false;
    const bv::Camera camera = oblique_camera(scene, p, 160, 120);
    const bv::Image a = bv::Renderer(scene, culled).render(p, camera);
    const bv::Image b = bv::Renderer(scene, unculled).render(p, camera);
    EXPECT_EQ(a, b) << "lighting " << int(lighting);
  }
}

TEST(Renderer, FloorGridIsDrawnBelowTheScene) {
  const bv::Scene scene = two_body_scene();
  const auto p = poses(0.0);
  bv::RenderOptions options;
  options.width = 320;
  options.height = 240;
  const bv::SceneBounds bounds(scene);
  const Eigen::AlignedBox3d box = bounds.at(p);
  options.show_floor_grid = true;
  options.floor_grid = bv::floor_grid_below(box);
  bv::Renderer renderer(scene, options);
  const bv::Camera camera = oblique_camera(scene, p, 320, 240);
  const bv::Image image = renderer.render(p, camera);
  // A grid corner far from the bodies is the grid's colour (lines are unlit).
  const bv::FloorGrid& g = options.floor_grid;
  // The far corner (the camera is on the +x, +z side), half a step along the last line.
  const Eigen::Vector3d corner(g.center_xz.x() - g.half_size_mm, g.y_mm, g.center_xz.y() - g.half_size_mm);
  const Eigen::Vector3d inward = corner + Eigen::Vector3d(g.spacing_mm * 0.5, 0, 0);
  Eigen::Vector2d px;
  ASSERT_TRUE(bt::project_to_pixel(camera, 320, 240, inward, px));
  bool found = false;  // a 1-pixel line: look in the 3x3 neighbourhood
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      found = found || bt::is_color(image, int(px.x()) + dx, int(px.y()) + dy, g.color, 40);
  EXPECT_TRUE(found) << "no grid line at " << px.transpose();
}

TEST(Renderer, RejectsWrongPoseCountAndBadOptions) {
  const bv::Scene scene = two_body_scene();
  bv::RenderOptions options;
  options.width = 32;
  options.height = 32;
  bv::Renderer renderer(scene, options);
  const std::vector<Eigen::Isometry3d> one(1, Eigen::Isometry3d::Identity());
  EXPECT_THROW(renderer.render(one, bv::Camera{}), std::invalid_argument);
  bv::RenderOptions bad = options;
  bad.width = 0;
  EXPECT_THROW(bv::Renderer(scene, bad), std::invalid_argument);
  bad = options;
  bad.anti_aliasing = bv::AntiAliasing::Multisample;
  bad.samples = 64;
  EXPECT_THROW(bv::Renderer(scene, bad), std::invalid_argument);
}
