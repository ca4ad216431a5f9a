// The camera model and its default framing (visual/render/camera.h): azimuth and
// elevation put the eye where VTK's camera would be; the fitted distance keeps the
// bounding sphere inside the picture; a sequence's camera (framing the union of all
// poses) keeps every vertex of the IRB 1600 inside every frame of the Eq. 3 motion.
// Projections use the test's own pinhole model (support/test_meshes.h).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "support/test_meshes.h"
#include "visual/render/camera.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;

TEST(Camera, AzimuthAndElevationPlaceTheEyeLikeVtk) {
  const bv::Sphere sphere{Eigen::Vector3d(10, 20, 30), 100};
  bv::CameraOptions o;
  o.distance_mm = 500;
  struct Case {
    double az, el;
    Eigen::Vector3d direction;  // from the target to the eye
  };
  const double s = std::sqrt(0.5);
  for (const Case& c : {Case{0, 0, {0, 0, 1}}, Case{90, 0, {1, 0, 0}}, Case{-90, 0, {-1, 0, 0}},
                        Case{0, 90, {0, 1, 0}}, Case{0, -45, {0, -s, s}}, Case{180, 0, {0, 0, -1}}}) {
    o.azimuth_deg = c.az;
    o.elevation_deg = c.el;
    const bv::Camera camera = bv::frame_camera(sphere, o, 4.0 / 3.0);
    EXPECT_TRUE(camera.target.isApprox(sphere.center));
    // 1e-12 of 500 mm: only the rounding of sin/cos at these angles.
    EXPECT_LT((camera.eye - (sphere.center + 500.0 * c.direction)).norm(), 1e-9) << c.az << " " << c.el;
    EXPECT_NEAR(camera.up.dot(c.direction), 0.0, 1e-12);  // up is perpendicular to the view
    EXPECT_NEAR(camera.up.norm(), 1.0, 1e-12);
  }
}

TEST(Camera, FittedDistanceKeepsTheSphereInsideThePicture) {
  // Points all over the sphere project inside the image, and the sphere touches the
  // narrower side: some point comes within 2 % of that side's half size of the border.
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  const bv::Sphere sphere{Eigen::Vector3d(-300, 450, 120), 800};
  for (const auto& [w, h] : {std::pair{640, 480}, {300, 600}})
    for (const auto& [az, el] : {std::pair{0.0, 0.0}, {30.0, 20.0}, {-120.0, 70.0}}) {
      bv::CameraOptions o;
      o.azimuth_deg = az;
      o.elevation_deg = el;
      const bv::Camera camera = bv::frame_camera(sphere, o, double(w) / h);
      double margin = 1e9;
      for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d p =
            sphere.center + sphere.radius * Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
        Eigen::Vector2d px;
        ASSERT_TRUE(bt::project_to_pixel(camera, w, h, p, px));
        ASSERT_TRUE(px.x() >= 0 && px.x() <= w && px.y() >= 0 && px.y() <= h) << px.transpose();
        margin = std::min({margin, px.x(), w - px.x(), px.y(), h - px.y()});
        // Inside the clip range too.
        const double depth = (p - camera.eye).dot((camera.target - camera.eye).normalized());
        ASSERT_GT(depth, camera.near_mm);
        ASSERT_LT(depth, camera.far_mm);
      }
      EXPECT_LT(margin, 0.02 * std::min(w, h) / 2.0) << w << "x" << h << " az " << az << " el " << el;
    }
}

TEST(Camera, RejectsBadOptions) {
  const bv::Sphere sphere{Eigen::Vector3d::Zero(), 1};
  bv::CameraOptions o;
  o.fov_y_deg = 0;
  EXPECT_THROW(bv::frame_camera(sphere, o, 1.0), std::invalid_argument);
  o = {};
  o.distance_mm = -5;
  EXPECT_THROW(bv::frame_camera(sphere, o, 1.0), std::invalid_argument);
  EXPECT_THROW(bv::frame_camera(sphere, {}, 0.0), std::invalid_argument);
}

TEST(Camera, SequenceCameraKeepsTheRobotInViewThroughEq3) {
  // q_i(t) = -a_i pi sin(pi t / 10), 25 s at 25 fps (the paper's Eq. 3, integrated).
  const bv::Scene scene = bv::load_scene(BONDSIM_SOURCE_DIR "/scripts/abb_irb1600_12.scn");
  const double a[6] = {1, 1.0 / 3, 2.0 / 9, 1, 11.5 / 18, 1};
  std::vector<bv::BodyPoses> frames;
  for (int k = 0; k <= 625; ++k) {
    bv::Pose q(6);
    for (int i = 0; i < 6; ++i) q[i] = -a[i] * std::numbers::pi * std::sin(std::numbers::pi * (k / 25.0) / 10.0);
    auto poses = bv::body_frames(scene, q);
    for (auto& p : poses) p = scene.system * p;
    frames.push_back(std::move(poses));
  }
  bv::CameraOptions o;
  o.azimuth_deg = 30;
  o.elevation_deg = 20;
  const bv::Camera camera = bv::frame_camera(bv::bounding_sphere(bv::sequence_bounds(scene, frames)), o, 640.0 / 480);
  for (std::size_t k = 0; k < frames.size(); k += 5)
    for (std::size_t b = 0; b < scene.bodies.size(); ++b)
      for (const bv::Mesh& mesh : scene.bodies[b].meshes)
        for (const Eigen::Vector3f& v : mesh.positions) {
          Eigen::Vector2d px;
          ASSERT_TRUE(bt::project_to_pixel(camera, 640, 480, frames[k][b] * v.cast<double>(), px));
          ASSERT_TRUE(px.x() >= 0 && px.x() <= 640 && px.y() >= 0 && px.y() <= 480)
              << "frame " << k << " body " << b << " leaves the picture at " << px.transpose();
        }
}
