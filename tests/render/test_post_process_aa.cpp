// The post-process anti-aliasing pass (AntiAliasing::PostProcess, visual/render/
// edge_smoothing.h) against the same frame drawn without anti-aliasing: it blends only a
// thin band along edges, leaves the inside of faces and the background alone, and
// keeps the picture's orientation.  Where the edges are comes from an independent
// pinhole projection (support/test_meshes.h), not from the renderer's matrices.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "support/test_meshes.h"
#include "visual/render/renderer.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;

namespace {

constexpr int width = 320, height = 240;
const Eigen::Vector3f red{0.91f, 0.0f, 0.0f};
// Not a multiple of 45 degrees, so both pairs of silhouette edges rasterise to
// staircases: steps of about 1 / tan(20 deg) = 2.7 pixels.
constexpr double tilt_deg = 20.0;

// A red 200 x 200 x 100 box seen face on by a camera on its +z axis, turned by
// `tilt_deg` about that axis: the picture is one square (no side face is visible from
// on the axis), whose edges are straight lines at a known slant.
bv::Scene square_scene() {
  bv::Scene scene;
  scene.system_name = "Square";
  scene.bodies.resize(1);
  scene.bodies[0].name = "Square";
  scene.bodies[0].meshes.push_back(bt::box_mesh({-100, -100, -50}, {100, 100, 50}));
  scene.bodies[0].color = red;
  scene.bodies[0].rendered = true;
  return scene;
}

std::vector<Eigen::Isometry3d> tilted() {
  std::vector<Eigen::Isometry3d> p(1, Eigen::Isometry3d::Identity());
  p[0].rotate(Eigen::AngleAxisd(tilt_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  return p;
}

bv::Camera face_on_camera() {
  bv::Camera camera;
  camera.eye = {0, 0, 800};
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 30.0;
  camera.near_mm = 100.0;
  camera.far_mm = 2000.0;
  return camera;
}

bv::Image render(const bv::Scene& scene, const std::vector<Eigen::Isometry3d>& p, const bv::Camera& camera,
                 bv::AntiAliasing aa) {
  bv::RenderOptions options;
  options.width = width;
  options.height = height;
  options.anti_aliasing = aa;
  return bv::Renderer(scene, options).render(p, camera);
}

// The square's front face corners in pixels (column, row from the top).
std::array<Eigen::Vector2d, 4> front_corners(const bv::Camera& camera) {
  const Eigen::Isometry3d pose = tilted()[0];
  std::array<Eigen::Vector2d, 4> px;
  const std::array<Eigen::Vector3d, 4> corners = {
      Eigen::Vector3d(-100, -100, 50), Eigen::Vector3d(100, -100, 50), Eigen::Vector3d(100, 100, 50),
      Eigen::Vector3d(-100, 100, 50)};
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_TRUE(bt::project_to_pixel(camera, width, height, pose * corners[i], px[i]));
  return px;
}

double distance_to_segment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (q - (a + t * ab)).norm();
}

// Distance of pixel (x, y)'s centre from the square's outline, and whether it is inside.
struct Place {
  double distance;
  bool inside;
};
Place place_of(int x, int y, const std::array<Eigen::Vector2d, 4>& c) {
  const Eigen::Vector2d q(x + 0.5, y + 0.5);
  double d = 1e9;
  int sign_sum = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = c[i];
    const Eigen::Vector2d& b = c[(i + 1) % 4];
    d = std::min(d, distance_to_segment(q, a, b));
    const Eigen::Vector2d e = b - a, r = q - a;
    sign_sum += e.x() * r.y() - e.y() * r.x() > 0 ? 1 : -1;
  }
  return {d, std::abs(sign_sum) == 4};
}

int red_of(const bv::Image& image, int x, int y) { return image.pixel(x, y)[0]; }

}  // namespace

TEST(PostProcessAntiAliasing, SlantedEdgeGetsIntermediateColoursInAThinBand) {
  const bv::Scene scene = square_scene();
  const bv::Camera camera = face_on_camera();
  const bv::Image sharp = render(scene, tilted(), camera, bv::AntiAliasing::None);
  const bv::Image smooth = render(scene, tilted(), camera, bv::AntiAliasing::PostProcess);
  const std::array<Eigen::Vector2d, 4> corners = front_corners(camera);
  const bv::RenderOptions defaults;
  const int background_red = int(std::lround(defaults.background.x() * 255.0f));

  // The red channel tells body from background by far (~250 against 82); "in between"
  // is more than 10 levels from both, i.e. a blend with a weight in about 6..94 %.
  int body_min_red = 255;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (!bt::is_color(sharp, x, y, defaults.background, 0)) body_min_red = std::min(body_min_red, red_of(sharp, x, y));
  ASSERT_GT(body_min_red - background_red, 100) << "the body is not told from the background";
  const auto in_between = [&](const bv::Image& image, int x, int y) {
    const int r = red_of(image, x, y);
    return r > background_red + 10 && r < body_min_red - 10;
  };

  int sharp_between = 0, smooth_between = 0, outside_band = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      sharp_between += in_between(sharp, x, y);
      if (!in_between(smooth, x, y)) continue;
      ++smooth_between;
      // The pass changes only pixels whose 4-neighbourhood holds both colours, so
      // their centres lie within |cos| + |sin| <= sqrt(2) pixels of the edge; 1.5
      // leaves room for the rasteriser's sub-pixel rounding.
      if (place_of(x, y, corners).distance > 1.5) ++outside_band;
    }
  EXPECT_EQ(sharp_between, 0) << "without anti-aliasing a pixel is body or background";
  EXPECT_EQ(outside_band, 0) << "blended pixels away from the projected edges";

  // Each edge crosses (length * sin 20 deg) rows or columns: one step of the staircase
  // each, and a smoothed step has at least one blended pixel.  At most the band of
  // width 2 * 1.5 pixels along the outline can be blended.
  double perimeter = 0.0;
  for (std::size_t i = 0; i < 4; ++i) perimeter += (corners[(i + 1) % 4] - corners[i]).norm();
  const double steps = perimeter * std::sin(tilt_deg * std::numbers::pi / 180.0);
  std::printf("square: %d blended pixels, %.0f staircase steps, outline %.0f px\n", smooth_between, steps, perimeter);
  EXPECT_GE(smooth_between, steps) << "perimeter " << perimeter << " px";
  EXPECT_LE(smooth_between, 3.0 * perimeter);
}

TEST(PostProcessAntiAliasing, FaceInsidesAndFarBackgroundAreUnchanged) {
  const bv::Scene scene = square_scene();
  const bv::Camera camera = face_on_camera();
  const bv::Image sharp = render(scene, tilted(), camera, bv::AntiAliasing::None);
  const bv::Image smooth = render(scene, tilted(), camera, bv::AntiAliasing::PostProcess);
  const std::array<Eigen::Vector2d, 4> corners = front_corners(camera);
  const Eigen::Vector3f background = bv::RenderOptions{}.background;
  // More than 2 pixels from the outline no 4-neighbourhood spans the edge, so the pass
  // writes the fetched texel back: the very same bytes (RGBA8 -> float -> RGBA8 is
  // exact), hence no tolerance.
  int inside = 0, outside = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Place p = place_of(x, y, corners);
      if (p.distance <= 2.0) continue;
      if (p.inside) {
        ++inside;
        ASSERT_EQ(smooth.pixel(x, y), sharp.pixel(x, y)) << x << "," << y;
        ASSERT_TRUE(bt::has_hue_of(smooth, x, y, red)) << x << "," << y;
      } else {
        ++outside;
        ASSERT_TRUE(bt::is_color(smooth, x, y, background, 0)) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 10000);  // the square is ~ 150 x 150 pixels
  EXPECT_GT(outside, 40000);
}

TEST(PostProcessAntiAliasing, ShadedFacesAwayFromEdgesAreUnchanged) {
  // An oblique view: three faces of the box with different shading, creases between
  // them, and the gradients of the lighting across each face.  Wherever the frame
  // without anti-aliasing is flat over a pixel's 3x3 neighbourhood (every channel within
  // 2 levels: far below the pass's contrast threshold of 1/16 in luma), the pass must
  // leave the pixel's bytes alone; and it must change something (the edges).
  const bv::Scene scene = square_scene();
  bv::CameraOptions co;
  co.azimuth_deg = 35.0;
  co.elevation_deg = 25.0;
  const auto p = tilted();
  const bv::Camera camera = bv::frame_camera(bv::bounding_sphere(bv::SceneBounds(scene).at(p)), co,
                                             double(width) / height);
  const bv::Image sharp = render(scene, p, camera, bv::AntiAliasing::None);
  const bv::Image smooth = render(scene, p, camera, bv::AntiAliasing::PostProcess);
  int flat = 0, changed = 0;
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      changed += smooth.pixel(x, y) != sharp.pixel(x, y);
      const auto c = sharp.pixel(x, y);
      bool is_flat = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          for (std::size_t k = 0; k < 3; ++k)
            is_flat = is_flat && std::abs(int(sharp.pixel(x + dx, y + dy)[k]) - int(c[k])) <= 2;
      if (!is_flat || bt::is_color(sharp, x, y, bv::RenderOptions{}.background, 0)) continue;
      ++flat;
      ASSERT_EQ(smooth.pixel(x, y), c) << x << "," << y;
    }
  EXPECT_GT(flat, 5000) << "too little of the body is flat: the check says nothing";
  EXPECT_GT(changed, 100);
}

TEST(PostProcessAntiAliasing, KeepsTheOrientationOfTheFrame) {
  // A picture with no mirror symmetry (the square moved to the upper left): the pass
  // must not flip or shift it, so the two frames differ only along the outline.
  const bv::Scene scene = square_scene();
  bv::Camera camera = face_on_camera();
  camera.eye = {120, -80, 800};
  camera.target = {120, -80, 0};
  const bv::Image sharp = render(scene, tilted(), camera, bv::AntiAliasing::None);
  const bv::Image smooth = render(scene, tilted(), camera, bv::AntiAliasing::PostProcess);
  int differing = 0, body = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      differing += smooth.pixel(x, y) != sharp.pixel(x, y);
      body += bt::has_hue_of(sharp, x, y, red);
    }
  EXPECT_GT(body, 5000);
  EXPECT_LT(differing, body / 10);
  // The square's centre projects to the upper left quarter.
  Eigen::Vector2d centre;
  ASSERT_TRUE(bt::project_to_pixel(camera, width, height, Eigen::Vector3d(0, 0, 50), centre));
  ASSERT_LT(centre.x(), width / 2);
  ASSERT_LT(centre.y(), height / 2);
  EXPECT_TRUE(bt::has_hue_of(smooth, int(centre.x()), int(centre.y()), red));
  const int mirrored_y = height - 1 - int(centre.y());
  EXPECT_FALSE(bt::has_hue_of(smooth, int(centre.x()), mirrored_y, red));
}
