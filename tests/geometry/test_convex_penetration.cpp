// The support functions and the support-function contact of two convex primitives
// (geometry/collision/support.h, convex_penetration.h) against hand geometry: box-box
// overlaps along a face and an edge, a sphere on a face and at an edge (a smooth
// minimum, found by the refinement), spheres and crossed cylinders, a sphere at a
// cylinder's rim, a cylinder lying, standing and tilted on a box, a cone standing,
// apex down and tilted, a convex frustum tilted, and the distance through touching.
// Every reference is a closed form written out here; depths and distances are compared
// at 1e-9 mm (measured errors are printed; rounding on these sizes is ~1e-13 mm).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "geometry/collision/convex_penetration.h"
#include "geometry/collision/fcl_shape.h"
#include "geometry/collision/pair_query.h"
#include "geometry/collision/support.h"

namespace bg = bondsim::geometry;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = std::numbers::pi;

Isometry3d pose(const Vector3d& t, double angle = 0, const Vector3d& axis = Vector3d::UnitZ()) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// The ground: a 1000 x 1000 x 100 box whose top face is z = 0.
const bg::ShapeGeometry kGround = bg::BoxShape{Vector3d(1000, 1000, 100)};
const Isometry3d kGroundPose = pose({0, 0, -50});

void expect_near(const Vector3d& a, const Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

bg::ConvexShape frustum() {  // a square frustum, base 16 x 16 at z = 0, top 8 x 8 at z = 12
  bg::ConvexShape f;
  for (const double z : {0.0, 12.0})
    for (const auto& [x, y] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}})
      f.vertices.emplace_back((z == 0 ? 8 : 4) * x, (z == 0 ? 8 : 4) * y, z);
  f.faces = {{3, 2, 1, 0}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return f;
}

// Checks a penetration against the ground: depth, normal -z (from the shape down into the
// ground), the deepest point at z = -depth and its image on the face.
void expect_in_ground(const bg::ContactPoint& p, double depth, const char* what) {
  EXPECT_NEAR(p.distance, -depth, kTol) << what;
  expect_near(p.normal, -Vector3d::UnitZ(), kTol);
  EXPECT_NEAR(p.on_a.z(), -depth, kTol) << what;
  EXPECT_NEAR(p.on_b.z(), 0.0, kTol) << what;
  std::printf("%s: depth error %.3g mm\n", what, std::abs(p.distance + depth));
}

}  // namespace

TEST(SupportPoint, AgainstTheShapesSampled) {
  // The support value against the largest n . x over points of the shape: the corners
  // (box, convex: exact), 3600 points on each rim circle (cylinder, cone: the sampled
  // maximum is below the true one by at most r (1 - cos(pi / 3600)) |d| = 3.8e-6 r |d|).
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  const bg::BoxShape box{Vector3d(4, 6, 10)};
  const bg::CylinderShape cyl{3, 8};
  const bg::ConeShape cone{3, 8};
  const bg::ConvexShape fr = frustum();
  for (int i = 0; i < 200; ++i) {
    const Vector3d d(g(rng), g(rng), g(rng));
    double box_max = -1e300;
    for (int c = 0; c < 8; ++c)
      box_max = std::max(box_max, Vector3d((c & 1) ? 2 : -2, (c & 2) ? 3 : -3, (c & 4) ? 5 : -5).dot(d));
    EXPECT_NEAR(bg::support_point(box, d).dot(d), box_max, 1e-12);
    double fr_max = -1e300;
    for (const auto& v : fr.vertices) fr_max = std::max(fr_max, v.dot(d));
    EXPECT_NEAR(bg::support_point(fr, d).dot(d), fr_max, 1e-12);
    double cyl_max = -1e300, cone_max = Vector3d(0, 0, 4).dot(d);
    for (int k = 0; k < 3600; ++k) {
      const double t = 2 * kPi * k / 3600;
      const Vector3d rim(3 * std::cos(t), 3 * std::sin(t), 4);
      cyl_max = std::max({cyl_max, rim.dot(d), Vector3d(rim.x(), rim.y(), -4).dot(d)});
      cone_max = std::max(cone_max, Vector3d(rim.x(), rim.y(), -4).dot(d));
    }
    const double facet = 3 * (1 - std::cos(kPi / 3600)) * d.norm() + 1e-12;
    const Vector3d sc = bg::support_point(cyl, d);
    EXPECT_GE(sc.dot(d), cyl_max - 1e-12);
    EXPECT_LE(sc.dot(d), cyl_max + facet);
    EXPECT_NEAR(std::hypot(sc.x(), sc.y()), 3.0, 1e-12);
    const Vector3d sk = bg::support_point(cone, d);
    EXPECT_GE(sk.dot(d), cone_max - 1e-12);
    EXPECT_LE(sk.dot(d), cone_max + facet);
    const Vector3d ss = bg::support_point(bg::SphereShape{2}, d);
    EXPECT_NEAR(ss.dot(d), 2 * d.norm(), 1e-12);
  }
  EXPECT_THROW(bg::support_point(bg::MeshShape{}, Vector3d::UnitX()), std::invalid_argument);
}

TEST(ConvexContact, BoxOnBoxAlongTheLeastOverlap) {
  // A 20 mm cube 0.7 mm into the ground, turned 30 degrees about z: the face normal.
  const bg::ShapeGeometry cube = bg::BoxShape{Vector3d(20, 20, 20)};
  expect_in_ground(bg::convex_contact(cube, pose({3, -2, 9.3}, kPi / 6), kGround, kGroundPose), 0.7,
                   "cube on its face");
  // Two cubes side by side, overlapping 0.3 in x and 5 in z: the least overlap is x.
  const auto p = bg::convex_contact(cube, pose({0, 0, 0}), cube, pose({19.7, 4, 15}));
  EXPECT_NEAR(p.distance, -0.3, kTol);
  expect_near(p.normal, Vector3d::UnitX(), kTol);
  // The cube on an edge (turned 45 degrees about x): its lowest edge 10 sqrt 2 below the
  // centre, 0.25 into the ground.
  const double c = 10 * std::sqrt(2.0) - 0.25;
  expect_in_ground(bg::convex_contact(cube, pose({1, 1, c}, kPi / 4, Vector3d::UnitX()), kGround, kGroundPose),
                   0.25, "cube on an edge");
}

TEST(ConvexContact, SphereOnAFaceAndAtAnEdge) {
  const bg::ShapeGeometry ball = bg::SphereShape{5};
  expect_in_ground(bg::convex_contact(ball, pose({2, 3, 4.2}), kGround, kGroundPose), 0.8, "sphere on a face");
  // At the ground's edge x = 500, z = 0: the centre 3 mm from the edge line, outside the
  // block, at 35 degrees below the horizontal.  The depth is 5 - 3, along the line from
  // the centre to the edge (a smooth minimum: the refinement finds it).
  const double a = 35 * kPi / 180;
  const Vector3d centre(500 + 3 * std::cos(a), 40, 3 * std::sin(a));
  const auto p = bg::convex_contact(ball, pose(centre), kGround, kGroundPose);
  EXPECT_NEAR(p.distance, -2.0, kTol);
  const Vector3d towards_edge = (Vector3d(500, 40, 0) - centre).normalized();
  expect_near(p.normal, towards_edge, 1e-9);
  expect_near(p.on_a, centre + 5 * towards_edge, 1e-8);
  std::printf("sphere at an edge: depth error %.3g mm\n", std::abs(p.distance + 2.0));
  // Apart by 1.5 there: -min f is the distance.
  const Vector3d apart(500 + 6.5 * std::cos(a), 40, 6.5 * std::sin(a));
  EXPECT_NEAR(bg::convex_contact(ball, pose(apart), kGround, kGroundPose).distance, 1.5, kTol);
}

TEST(ConvexContact, CurvedOnCurved) {
  // Two spheres: r1 + r2 - |c|.
  const auto s = bg::convex_contact(bg::SphereShape{4}, pose({1, 2, 3}), bg::SphereShape{3},
                                    pose(Vector3d(1, 2, 3) + 6 * Vector3d(2, -1, 2) / 3));
  EXPECT_NEAR(s.distance, -1.0, kTol);
  expect_near(s.normal, Vector3d(2, -1, 2) / 3, kTol);
  // Crossed cylinders (axes x and y), radii 4 and 3, centres 6.5 apart along z.
  const auto x = bg::convex_contact(bg::CylinderShape{4, 50}, pose({0, 0, 0}, kPi / 2, Vector3d::UnitY()),
                                    bg::CylinderShape{3, 50}, pose({0, 0, 6.5}, kPi / 2, Vector3d::UnitX()));
  EXPECT_NEAR(x.distance, -0.5, kTol);
  expect_near(x.normal, Vector3d::UnitZ(), kTol);
  // A sphere of radius 2 at a cylinder's rim (radius 10, top at z = 10): the centre 1.5
  // from the rim circle, in the plane of the axis, at 40 degrees above the top face's
  // plane.  Depth 0.5, normal along the centre-to-rim line.
  const double a = 40 * kPi / 180;
  const Vector3d radial = Vector3d(3, 4, 0) / 5;
  const Vector3d rim = 10 * radial + Vector3d(0, 0, 10);
  const Vector3d centre = rim + 1.5 * (std::cos(a) * radial + std::sin(a) * Vector3d::UnitZ());
  const auto r = bg::convex_contact(bg::SphereShape{2}, pose(centre), bg::CylinderShape{10, 20}, pose({0, 0, 0}));
  EXPECT_NEAR(r.distance, -0.5, kTol);
  // A smooth minimum: f is flat there to second order and the descent stops at a
  // tangential gradient of 1e-12 |w| or where it enters a basin already found; the
  // normal was measured 1.5e-8 off (the depth 1e-15), 3e-8 allowed.
  expect_near(r.normal, (rim - centre).normalized(), 3e-8);
  std::printf("sphere at a rim: depth error %.3g mm\n", std::abs(r.distance + 0.5));
}

TEST(ConvexContact, CylinderLyingStandingTiltedOnABox) {
  const bg::ShapeGeometry cyl = bg::CylinderShape{10, 100};
  // Lying (axis along the ground at 25 degrees from x): the depth is r - z_c.
  Isometry3d lying = pose({5, 6, 9.25}, 25 * kPi / 180);
  lying.linear() = lying.linear() * Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()).toRotationMatrix();
  expect_in_ground(bg::convex_contact(cyl, lying, kGround, kGroundPose), 0.75, "cylinder lying");
  // Standing: l/2 - z_c.
  expect_in_ground(bg::convex_contact(cyl, pose({5, 6, 49.6}), kGround, kGroundPose), 0.4, "cylinder standing");
  // Tilted by t about x: the lowest rim point is l/2 cos t + r sin t below the centre.
  for (const double deg : {10.0, 37.0, 80.0}) {
    const double t = deg * kPi / 180;
    const double reach = 50 * std::cos(t) + 10 * std::sin(t);
    expect_in_ground(bg::convex_contact(cyl, pose({5, 6, reach - 1.3}, t, Vector3d::UnitX()), kGround, kGroundPose),
                     1.3, "cylinder tilted");
  }
}

TEST(ConvexContact, ConeAndFrustumOnABox) {
  const bg::ShapeGeometry cone = bg::ConeShape{10, 30};
  expect_in_ground(bg::convex_contact(cone, pose({3, 1, 14.5}), kGround, kGroundPose), 0.5, "cone standing");
  expect_in_ground(bg::convex_contact(cone, pose({3, 1, 14.2}, kPi, Vector3d::UnitX()), kGround, kGroundPose),
                   0.8, "cone on its apex");
  // Tilted by t about y: the apex at z_c + 15 u_z, the lowest base rim point at
  // z_c - 15 u_z - r sqrt(1 - u_z^2), u = R e_z; the deeper one decides.
  for (const double deg : {20.0, 75.0, 150.0}) {
    const double t = deg * kPi / 180;
    const double uz = std::cos(t);
    const double lowest = std::min(15 * uz, -15 * uz - 10 * std::sqrt(1 - uz * uz));
    expect_in_ground(bg::convex_contact(cone, pose({3, 1, -lowest - 0.6}, t, Vector3d::UnitY()), kGround, kGroundPose),
                     0.6, "cone tilted");
  }
  // The frustum turned about a diagonal: its lowest vertex decides.
  const bg::ConvexShape fr = frustum();
  const Isometry3d turned = pose({0, 0, 0}, 0.4, Vector3d(1, 2, 0.5));
  double lowest = 1e300;
  for (const auto& v : fr.vertices) lowest = std::min(lowest, (turned * v).z());
  Isometry3d at = turned;
  at.translation().z() = -lowest - 0.9;
  expect_in_ground(bg::convex_contact(bg::ShapeGeometry(fr), at, kGround, kGroundPose), 0.9, "frustum tilted");
}

TEST(ConvexContact, DistanceThroughTouchingThroughTheQuery) {
  // A tilted cylinder lowered through the ground's face by query_contacts: below 0 the
  // support functions, above GJK polished by them; on both sides the closed form
  // (the lowest rim point), within 1e-9 mm.
  bg::CollisionShape c;
  c.geometry = bg::CylinderShape{10.84, 200};
  c.source = "cylinder";
  bg::CollisionShape g;
  g.geometry = kGround;
  g.local = kGroundPose;
  g.source = "ground";
  const bg::FclShape cyl = bg::make_fcl_shape(c), ground = bg::make_fcl_shape(g);
  const double t = 0.3;
  const double reach = 100 * std::cos(t) + 10.84 * std::sin(t);
  double worst = 0;
  for (int k = -12; k <= 12; ++k) {
    const double gap = k == 0 ? 0 : std::copysign(std::pow(10.0, -std::abs(k)), k);
    const auto r = bg::query_contacts({cyl}, pose({1, 2, reach + gap}, t, Vector3d(1, 1, 0)), {ground},
                                      Isometry3d::Identity(), 0);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(r[0].distance, gap, kTol) << gap;
    expect_near(r[0].normal, -Vector3d::UnitZ(), 1e-9);
    worst = std::max(worst, std::abs(r[0].distance - gap));
  }
  std::printf("through touching: worst distance error %.3g mm\n", worst);
}

TEST(ConvexContact, MeshIsRefused) {
  EXPECT_THROW(bg::convex_contact(bg::MeshShape{}, Isometry3d::Identity(), kGround, kGroundPose),
               std::invalid_argument);
}
