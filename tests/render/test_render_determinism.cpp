// The same input gives the same bytes (visual/render/renderer.h): a pose rendered
// again after other poses, by a second Renderer (with each anti-aliasing mode), and by
// two separate processes of `bondsim-visual render` (the PNG files compared byte for
// byte; the default mode, post-process anti-aliasing).

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "support/run_command.h"
#include "visual/image/png_codec.h"
#include "visual/render/renderer.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;

namespace {

std::vector<Eigen::Isometry3d> viewer_poses(const bv::Scene& scene, const std::vector<double>& degrees) {
  bv::Pose pose(static_cast<Eigen::Index>(degrees.size()));
  for (std::size_t i = 0; i < degrees.size(); ++i) pose[static_cast<Eigen::Index>(i)] = degrees[i] * std::numbers::pi / 180;
  auto frames = bv::body_frames(scene, pose);
  for (auto& f : frames) f = scene.system * f;
  return frames;
}

}  // namespace

TEST(RenderDeterminism, SameInputSameBytesInOneProcess) {
  const bv::Scene scene = bv::load_scene(BONDSIM_SOURCE_DIR "/scripts/abb_irb1600_12.scn");
  const auto a = viewer_poses(scene, {30, 20, -20, 45, 60, 10});
  const auto b = viewer_poses(scene, {-120, -40, 30, 0, -90, 200});
  bv::CameraOptions co;
  co.azimuth_deg = 30;
  co.elevation_deg = 20;
  const bv::Camera camera = bv::frame_camera(bv::Sphere{Eigen::Vector3d(300, 700, 0), 1400}, co, 640.0 / 480);
  for (const bv::AntiAliasing aa :
       {bv::AntiAliasing::None, bv::AntiAliasing::PostProcess, bv::AntiAliasing::Multisample}) {
    SCOPED_TRACE("anti-aliasing mode " + std::to_string(int(aa)));
    bv::RenderOptions options;
    options.anti_aliasing = aa;
    options.show_floor_grid = true;
    options.floor_grid = bv::floor_grid_below(bv::SceneBounds(scene).at(a));

    bv::Renderer first(scene, options);
    const bv::Image a1 = first.render(a, camera);
    const bv::Image b1 = first.render(b, camera);
    const bv::Image a2 = first.render(a, camera);
    EXPECT_EQ(a1, a2);
    EXPECT_NE(a1, b1);  // the poses do show: not a constant picture
    bv::Renderer second(scene, options);
    EXPECT_EQ(second.render(b, camera), b1);
    EXPECT_EQ(second.render(a, camera), a1);
  }
}

TEST(RenderDeterminism, TwoProcessesWriteIdenticalFiles) {
  const bt::ScratchDir dir("determinism");
  const std::string command = std::string(BONDSIM_VISUAL_EXE) + " render " BONDSIM_SOURCE_DIR
                              "/scripts/abb_irb1600_12.scn --pose 30,20,-20,45,60,10 --azimuth 30 "
                              "--elevation 20 --grid --size 320x240 --out ";
  ASSERT_EQ(bt::run_command(command + (dir.path / "one.png").string()).exit_code, 0);
  ASSERT_EQ(bt::run_command(command + (dir.path / "two.png").string()).exit_code, 0);
  const auto one = bt::read_bytes(dir.path / "one.png");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, bt::read_bytes(dir.path / "two.png"));
  const bv::Image image = bv::decode_png(one);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
}
