// The contact of the paper's V1 pendulum with its ground (scripts/
// impact_pendulum_v1_contact.scn) at 1000 poses against the closed form, with the rod as
// the script's exact cylinder and as a faceted STL part.
//
// The geometry, from the script: the rod T0000175 is a cylinder of diameter 21.68 mm
// (r = 10.84) and length 1000 mm turned onto body 1's +y axis, so its end disc is
// centred on the tip (0, 1000, 0) of body 1; joint 1 turns body 1 about z by q.  In the
// root frame (the system frame; the Project's euler only places it in the viewer) the
// rod axis is u = (-sin q, cos q, 0) and the tip is 1000 u.  The ground block T0000174
// (50 x 1500 x 500, corner shifted to x 173.648, y -500) has the face x = 173.648 facing
// the pendulum, spanning y in [-500, 1000], z in [0, 500].  The end disc's extreme x is
// tip_x + r sqrt(1 - u_x^2) = -1000 sin q + r cos q, at z = 0 on the face's edge, so
//   d(q) = 173.648 - (-1000 sin q + r cos q),
// the least distance while that rim point is the rod's nearest to the face (q in
// [-10, -1] degrees: the hub at the pivot reaches only x = 12 mm) and, penetrating,
// the least translation out while |d| < r (moving the rod down by r, out of the block's
// z >= 0, is the other way out).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/meshfile/write_stl.h"
#include "tests/geometry/test_meshes.h"
#include "tests/visual/script_files.h"
#include "tests/visual/temp_dir.h"
#include "visual/scene/scene_contacts.h"
#include "visual/script/build_scene.h"
#include "visual/script/load_script.h"
#include "visual/script/parser.h"

namespace bv = bondsim::visual;
namespace bg = bondsim::geometry;
namespace bt = bondsim::testing;

namespace {

constexpr double kRadius = 10.84;
constexpr double kFace = 173.648;
constexpr double kDeg = std::numbers::pi / 180.0;

double closed_form(double q) { return kFace - (-1000.0 * std::sin(q) + kRadius * std::cos(q)); }

bv::Scene build(const std::string& text, const std::vector<std::string>& part_dirs = {}) {
  bv::BuildOptions options;
  options.env_parts = "";
  options.part_dirs.assign(part_dirs.begin(), part_dirs.end());
  return bv::build_scene(bv::parse_script_text(text, "t.scn"), options);
}

// 1000 poses from -1 to -10 degrees: d from 152 mm down to -10.68 mm.
double pose_angle(int i) { return (-1.0 - 9.0 * i / 999.0) * kDeg; }

}  // namespace

TEST(ContactsPendulum, ExactCylinderAgainstTheClosedFormAt1000Poses) {
  const bv::Scene scene = build(bt::read_text(bt::paper_script("impact_pendulum_v1_contact.scn")));
  const bv::SceneContacts contacts(scene);
  double worst_apart = 0, worst_inside = 0, worst_normal = 0, worst_face = 0;
  int penetrating = 0;
  for (int i = 0; i < 1000; ++i) {
    const double q = pose_angle(i);
    bv::Pose pose(1);
    pose << q;
    const auto points = contacts.query(0, pose);
    ASSERT_EQ(points.size(), 1u) << q / kDeg;
    const auto& p = points[0];
    const double d = closed_form(q);
    (d > 0 ? worst_apart : worst_inside) = std::max(d > 0 ? worst_apart : worst_inside, std::abs(p.distance - d));
    // The witness on the ground is on its face, the normal is +x (from the rod to the
    // ground), and the two points are d apart along it.
    worst_face = std::max(worst_face, std::abs(p.on_b.x() - kFace));
    worst_normal = std::max(worst_normal, (p.normal - Eigen::Vector3d::UnitX()).norm());
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR((p.on_b - p.on_a).dot(p.normal), p.distance, 1e-3);
    if (d < 0) ++penetrating;
  }
  EXPECT_GT(penetrating, 50);
  // Both sides come from the support functions (geometry/collision/convex_penetration.h):
  // the block's face normal is the exact minimiser, so the depth and the gap are the
  // closed form to rounding (measured 2.6e-13 mm on both sides; separated, GJK's answer
  // polished by them) and the normal is +x to rounding.  The 1e-6 mm, and 1e-9
  // for the normal.
  EXPECT_LT(worst_apart, 1e-6);
  EXPECT_LT(worst_inside, 1e-6);
  EXPECT_LT(worst_face, 1e-6);
  EXPECT_LT(worst_normal, 1e-9);
  std::printf("exact cylinder: worst distance error %.3g mm apart, %.3g mm penetrating, normal %.3g, "
              "face %.3g mm\n", worst_apart, worst_inside, worst_normal, worst_face);
}

TEST(ContactsPendulum, DistanceIsContinuousThroughTouching) {
  // The touching angle q0 (closed form d(q0) = 0, by bisection on [-10, -5] degrees,
  // where d goes from -10.7 to +76 mm), then poses from 1e-6 rad apart to 1e-6 rad
  // penetrating, a few of them within rounding of touching: the query against the
  // closed form on both sides, to 1e-9 mm (the separated side is GJK polished by the
  // support functions, the penetrating side the support functions alone; a step at
  // touching between the two would show here).
  const bv::Scene scene = build(bt::read_text(bt::paper_script("impact_pendulum_v1_contact.scn")));
  const bv::SceneContacts contacts(scene);
  double lo = -10 * kDeg, hi = -5 * kDeg;  // d(lo) < 0 < d(hi)
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (closed_form(mid) < 0 ? lo : hi) = mid;
  }
  const double q0 = 0.5 * (lo + hi);
  int apart = 0, inside = 0;
  double worst = 0;
  for (int k = -40; k <= 40; ++k) {
    const double step = k == 0 ? 0 : std::copysign(1e-6 * std::pow(10.0, -std::abs(k) / 5.0), k);
    const double q = q0 + step;  // k < 0: q < q0, deeper
    bv::Pose pose(1);
    pose << q;
    const auto points = contacts.query(0, pose);
    ASSERT_EQ(points.size(), 1u);
    const double d = closed_form(q);
    worst = std::max(worst, std::abs(points[0].distance - d));
    EXPECT_NEAR(points[0].distance, d, 1e-9) << "q - q0 = " << step;
    (d > 0 ? apart : inside) += 1;
  }
  EXPECT_GT(apart, 10);
  EXPECT_GT(inside, 10);
  std::printf("through touching: worst distance error %.3g mm\n", worst);
}

TEST(ContactsPendulum, FacetedCylinderPartWithinItsFacetingBound) {
  // The rod as a 64-sided STL prism with its corners on the circle: its extreme x lies
  // between r cos(pi/n) and r from the axis, so its distance exceeds the exact one by
  // at most r (1 - cos(pi/n)) = 0.0131 mm (never less), plus the STL's single-precision
  // corners (an ulp at 1000 mm is 6.1e-5 mm: 1e-4 allowed).
  const int n = 64;
  bt::TempDir dir;
  bg::write_binary_stl(dir.path() / "Rod.stl", bt::prism_mesh(n, kRadius, 1000.0), "Rod");
  std::string text = bt::read_text(bt::paper_script("impact_pendulum_v1_contact.scn"));
  const std::string cylinder = "cylinder T0000175 diameter 21.680000 resolution 16 length 1000.000000;";
  const auto at = text.find(cylinder);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, cylinder.size(), "Part Rod;");
  const std::string use = "Set Pendulum add T0000175";
  text.replace(text.find(use), use.size(), "Set Pendulum add Rod");
  const bv::Scene scene = build(text, {dir.path().string()});
  const bv::SceneContacts contacts(scene);
  const double bound = kRadius * (1.0 - std::cos(std::numbers::pi / n));
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < 1000; ++i) {
    const double q = pose_angle(i);
    if (closed_form(q) <= 0) continue;  // separated poses: the mesh's distance query
    bv::Pose pose(1);
    pose << q;
    const auto points = contacts.query(0, pose);
    ASSERT_EQ(points.size(), 1u);
    const double excess = points[0].distance - closed_form(q);
    lo = std::min(lo, excess);
    hi = std::max(hi, excess);
    EXPECT_NEAR(points[0].normal.norm(), 1.0, 1e-12);
    EXPECT_GT(points[0].normal.x(), 0.999);
  }
  EXPECT_GE(lo, -1e-4);
  EXPECT_LE(hi, bound + 1e-4);
  std::printf("faceted cylinder (n = %d): distance minus exact in [%.3g, %.3g] mm, bound %.3g mm\n", n,
              lo, hi, bound);
}
