// The camera bound of a live run (visual/serve/workspace_bounds.h): every vertex of every
// rendered body, at any pose within the joint limits, lies inside the sphere.  Checked by
// moving the bodies with the scene's own kinematics over random poses and the extreme
// ones (each joint at -limit, 0, +limit), which is independent of the bound's derivation.

#include <gtest/gtest.h>

#include <random>

#include "visual/scene/kinematics.h"
#include "visual/script/build_scene.h"
#include "visual/script/load_script.h"
#include "visual/script/parser.h"
#include "visual/serve/scene_service.h"
#include "visual/serve/workspace_bounds.h"

namespace bv = bondsim::visual;

namespace {

std::string script(const std::string& name) { return std::string(BONDSIM_SOURCE_DIR) + "/scripts/" + name; }

// Largest distance of a rendered vertex from the sphere's centre, over `poses`.
double farthest(const bv::Scene& scene, const bv::Sphere& s, const std::vector<bv::Pose>& poses) {
  double far = 0.0;
  for (const bv::Pose& q : poses) {
    const bv::BodyPoses frames = bv::viewer_body_poses(scene, q);
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      if (!scene.bodies[b].rendered) continue;
      for (const auto& mesh : scene.bodies[b].meshes)
        for (const auto& p : mesh.positions) far = std::max(far, (frames[b] * p.cast<double>() - s.center).norm());
    }
  }
  return far;
}

std::vector<bv::Pose> sample_poses(const bv::Scene& scene, int random_count) {
  // One value per independent joint, each within its limit (a full turn without one).
  std::vector<double> limits;
  for (const std::size_t k : bv::pose_joints(scene))
    limits.push_back(scene.joints[k].limit > 0 ? scene.joints[k].limit : 3.14159);
  const auto n = static_cast<Eigen::Index>(limits.size());
  std::vector<bv::Pose> poses;
  std::mt19937 rng(11);
  for (int i = 0; i < random_count; ++i) {
    bv::Pose q(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double lim = limits[static_cast<std::size_t>(j)];
      q[j] = std::uniform_real_distribution<double>(-lim, lim)(rng);
    }
    poses.push_back(q);
  }
  // Corners of the limit box (3^n poses, n <= 10: 59049).
  std::size_t total = 1;
  for (Eigen::Index j = 0; j < n; ++j) total *= 3;
  for (std::size_t c = 0; c < total; ++c) {
    bv::Pose q(n);
    std::size_t code = c;
    for (Eigen::Index j = 0; j < n; ++j, code /= 3)
      q[j] = (static_cast<double>(code % 3) - 1.0) * limits[static_cast<std::size_t>(j)];
    poses.push_back(q);
  }
  return poses;
}

}  // namespace

TEST(CosimWorkspaceBounds, Irb1600EveryReachablePoseIsInside) {
  const bv::Scene scene = bv::load_scene(script("abb_irb1600_12.scn"));
  const bv::WorkspaceBounds w = bv::reachable_workspace(scene);
  EXPECT_TRUE(w.warnings.empty());
  const double far = farthest(scene, w.sphere, sample_poses(scene, 2000));
  // Mesh vertices are floats (mm values up to ~2000: rounding ~1e-4 mm).
  EXPECT_LE(far, w.sphere.radius + 1e-3);
  // Not needlessly large either.  The bound ignores the revolute joints' limits (joint 3
  // turns only +-55 deg, so the arm never straightens): its radius is 1.34 times the
  // sampled reach; 1.4 keeps it from growing unnoticed.
  EXPECT_LT(w.sphere.radius, 1.4 * far);
}

TEST(CosimWorkspaceBounds, PendulumEveryAngleIsInside) {
  for (const char* name : {"impact_pendulum_v1.scn", "impact_pendulum_v2.scn"}) {
    const bv::Scene scene = bv::load_scene(script(name));
    const bv::WorkspaceBounds w = bv::reachable_workspace(scene);
    std::vector<bv::Pose> poses;
    for (int deg = -180; deg <= 180; ++deg) poses.push_back(bv::Pose::Constant(1, deg * 3.141592653589793 / 180.0));
    const double far = farthest(scene, w.sphere, poses);
    EXPECT_LE(far, w.sphere.radius + 1e-3) << name;
    EXPECT_LT(w.sphere.radius, 1.05 * far) << name;  // a full turn reaches the bound
  }
}

TEST(CosimWorkspaceBounds, JointTreeEveryReachablePoseIsInside) {
  // A branching arm (joints 3 and 2 both on body 1, 4 on 2), a free box (three
  // prismatic and three revolute joints, the first on the base) and a slide on the base
  // driven by joint 3 (a mimic joint: it travels 9 x joint 3's limit + 15 mm).
  bv::BuildOptions options;
  options.env_parts = "";
  const bv::Scene scene = bv::build_scene(bv::parse_script_text(R"(
Robot T (euler -90 -90 90)
  Joint 1 (shift z 300) revolute z
  Joint 2 (shift x 100 z 200) revolute y
  Joint 3 (shift x -50 y 80) prismatic x on 1
  Joint 4 (shift x 400) revolute z on 2
  Joint 5 (shift x 900 z 40) prismatic x on 0
  Joint 6 prismatic y
  Joint 7 prismatic z
  Joint 8 revolute x
  Joint 9 revolute y
  Joint 10 revolute z
  Joint 11 (shift y 900) prismatic x on 0 follows 3 times -9 plus 15
  maximum (170 120 60 180 150 100 50 180 180 180)
;
cube Block 200 60 60;
cube Box 80 80 80;
Set T#1 add Block;
Set T#3 add Block (shift x -100);
Set T#4 add Block (euler 0 -90 0);
Set T#10 add Box (shift x -40 y -40 z -40);
Set T#11 add Block (shift x -100);
Render T#1; Render T#3; Render T#4; Render T#10; Render T#11;
)",
                                                                 "tree.scn"),
                                          options);
  const bv::WorkspaceBounds w = bv::reachable_workspace(scene);
  EXPECT_TRUE(w.warnings.empty());
  const double far = farthest(scene, w.sphere, sample_poses(scene, 2000));
  EXPECT_LE(far, w.sphere.radius + 1e-3);
  // One sphere per branch on the base, then the sphere holding them all: 1.26 times the
  // sampled reach.
  EXPECT_LT(w.sphere.radius, 1.35 * far);
}

TEST(CosimWorkspaceBounds, EnclosingSphereHoldsBoth) {
  const bv::Sphere a{Eigen::Vector3d(0, 0, 0), 1.0}, b{Eigen::Vector3d(3, 0, 0), 0.5};
  const bv::Sphere s = bv::enclosing_sphere(a, b);
  EXPECT_NEAR(s.radius, 2.25, 1e-12);  // from -1 to 3.5
  EXPECT_NEAR(s.center.x(), 1.25, 1e-12);
  const bv::Sphere inner{Eigen::Vector3d(0.2, 0, 0), 0.1};
  EXPECT_EQ(bv::enclosing_sphere(a, inner).radius, 1.0);
  EXPECT_EQ(bv::enclosing_sphere(inner, a).radius, 1.0);
}
