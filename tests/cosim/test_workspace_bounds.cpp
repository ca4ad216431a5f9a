// The camera bound of a live run (visual/serve/workspace_bounds.h): every vertex of every
// rendered body, at any pose within the joint limits, lies inside the sphere.  Checked by
// moving the bodies with the scene's own kinematics over random poses and the extreme
// ones (each joint at -limit, 0, +limit), which is independent of the bound's derivation.

#include <gtest/gtest.h>

#include <random>

#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"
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
  const auto n = static_cast<Eigen::Index>(scene.joints.size());
  std::vector<bv::Pose> poses;
  std::mt19937 rng(11);
  for (int i = 0; i < random_count; ++i) {
    bv::Pose q(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double lim = scene.joints[static_cast<std::size_t>(j)].limit > 0 ? scene.joints[static_cast<std::size_t>(j)].limit : 3.14159;
      q[j] = std::uniform_real_distribution<double>(-lim, lim)(rng);
    }
    poses.push_back(q);
  }
  // Corners of the limit box (3^n poses, n <= 6: 729).
  std::size_t total = 1;
  for (Eigen::Index j = 0; j < n; ++j) total *= 3;
  for (std::size_t c = 0; c < total; ++c) {
    bv::Pose q(n);
    std::size_t code = c;
    for (Eigen::Index j = 0; j < n; ++j, code /= 3) {
      const double lim = scene.joints[static_cast<std::size_t>(j)].limit > 0 ? scene.joints[static_cast<std::size_t>(j)].limit : 3.14159;
      q[j] = (static_cast<double>(code % 3) - 1.0) * lim;
    }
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

TEST(CosimWorkspaceBounds, EnclosingSphereHoldsBoth) {
  const bv::Sphere a{Eigen::Vector3d(0, 0, 0), 1.0}, b{Eigen::Vector3d(3, 0, 0), 0.5};
  const bv::Sphere s = bv::enclosing_sphere(a, b);
  EXPECT_NEAR(s.radius, 2.25, 1e-12);  // from -1 to 3.5
  EXPECT_NEAR(s.center.x(), 1.25, 1e-12);
  const bv::Sphere inner{Eigen::Vector3d(0.2, 0, 0), 0.1};
  EXPECT_EQ(bv::enclosing_sphere(a, inner).radius, 1.0);
  EXPECT_EQ(bv::enclosing_sphere(inner, a).radius, 1.0);
}
