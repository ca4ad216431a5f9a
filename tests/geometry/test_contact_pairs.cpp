// Contact queries between two bodies of FCL shapes (geometry/collision/pair_query.h)
// against hand geometry: box-box, sphere-box, cylinder-box and mesh-mesh, separated and
// penetrating, in rotated and shifted body frames; the normal unit and from A to B, the
// witness points on the surfaces, the four corners of a box resting on a face, the
// margin.  Exact shapes are compared at 1e-9 mm (FCL's distance tolerance, set to
// 1e-9); penetration depths from FCL's closed-form box-box and sphere-box and from the
// support functions (the other primitive pairs) came out exact to 1e-9 mm here too.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry/collision/fcl_shape.h"
#include "geometry/collision/pair_query.h"
#include "tests/geometry/test_meshes.h"

namespace bg = bondsim::geometry;
namespace bt = bondsim::testing;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

constexpr double kTol = 1e-9;

bg::FclShape shape(bg::ShapeGeometry g, const Isometry3d& local = Isometry3d::Identity()) {
  bg::CollisionShape s;
  s.geometry = std::move(g);
  s.local = local;
  s.source = "test shape";
  return bg::make_fcl_shape(s);
}

bg::FclShape mesh(bg::TriangleSoup soup) {
  return shape(bg::MeshShape{std::make_shared<const bg::TriangleSoup>(std::move(soup))});
}

Isometry3d pose(const Vector3d& t, double angle = 0, const Vector3d& axis = Vector3d::UnitZ()) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// The ground: a 1000 x 1000 x 100 block whose top face is z = 0.
bg::FclShape ground() { return shape(bg::BoxShape{Vector3d(1000, 1000, 100)}, pose({0, 0, -50})); }

void expect_near(const Vector3d& a, const Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

void expect_unit(const bg::ContactPoint& p) { EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12); }

}  // namespace

TEST(ContactPairs, BoxAboveBoxIsOneNearestPairAlongTheGap) {
  // A 20 mm cube turned 30 degrees about z, its bottom at z = 7.5.
  const auto cube = shape(bg::BoxShape{Vector3d(20, 20, 20)});
  const auto r = bg::query_contacts({cube}, pose({3, 4, 17.5}, std::numbers::pi / 6), {ground()},
                                    Isometry3d::Identity(), 0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].distance, 7.5, kTol);
  EXPECT_NEAR(r[0].on_a.z(), 7.5, kTol);
  EXPECT_NEAR(r[0].on_b.z(), 0.0, kTol);
  expect_near(r[0].normal, -Vector3d::UnitZ(), 1e-12);  // from the cube down to the ground
  expect_unit(r[0]);
}

TEST(ContactPairs, BoxRestingFlatGivesItsFourCornersAtTheDepth) {
  const double depth = 0.25;
  const double half = 10;
  const auto cube = shape(bg::BoxShape{Vector3d(20, 20, 20)});
  const double angle = 0.4;
  const Isometry3d at = pose({30, -20, half - depth}, angle);
  const auto r = bg::query_contacts({cube}, at, {ground()}, Isometry3d::Identity(), 0);
  ASSERT_EQ(r.size(), 4u);
  int matched = 0;
  for (const auto& p : r) {
    EXPECT_NEAR(p.distance, -depth, kTol);
    expect_near(p.normal, -Vector3d::UnitZ(), 1e-12);
    expect_unit(p);
    EXPECT_NEAR(p.on_a.z(), -depth, kTol);  // the cube's bottom corner, inside the ground
    EXPECT_NEAR(p.on_b.z(), 0.0, kTol);     // below it on the ground's face
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0}) {
        const Vector3d corner = at * Vector3d(sx * half, sy * half, -half);
        if ((p.on_a - corner).norm() < 1e-9) ++matched;
      }
  }
  EXPECT_EQ(matched, 4);
}

TEST(ContactPairs, GroundAgainstBoxTurnsTheNormalAround) {
  const auto cube = shape(bg::BoxShape{Vector3d(20, 20, 20)});
  const auto r = bg::query_contacts({ground()}, Isometry3d::Identity(), {cube}, pose({0, 0, 9.5}), 0);
  ASSERT_EQ(r.size(), 4u);
  for (const auto& p : r) {
    EXPECT_NEAR(p.distance, -0.5, kTol);
    expect_near(p.normal, Vector3d::UnitZ(), 1e-12);  // from the ground up into the cube
    EXPECT_NEAR(p.on_a.z(), 0.0, kTol);
    EXPECT_NEAR(p.on_b.z(), -0.5, kTol);
  }
}

TEST(ContactPairs, SphereAgainstATurnedBox) {
  // A box turned 45 degrees about x; a sphere of radius 5 off its +y face direction.
  const auto box = shape(bg::BoxShape{Vector3d(40, 20, 20)});
  const Isometry3d box_at = pose({1, 2, 3}, std::numbers::pi / 4, Vector3d::UnitX());
  const Vector3d face_normal = box_at.linear() * Vector3d::UnitY();
  const Vector3d face_point = box_at * Vector3d(5, 10, 2);
  const auto sphere = shape(bg::SphereShape{5});
  for (const double gap : {3.0, -1.5}) {
    const Vector3d centre = face_point + (5 + gap) * face_normal;
    const auto r = bg::query_contacts({sphere}, pose(centre), {box}, box_at, 0);
    ASSERT_EQ(r.size(), 1u) << gap;
    EXPECT_NEAR(r[0].distance, gap, kTol);
    expect_near(r[0].normal, -face_normal, 1e-9);  // from the sphere towards the box
    expect_near(r[0].on_a, centre - 5 * face_normal, 1e-9);
    expect_near(r[0].on_b, face_point, 1e-9);
  }
}

TEST(ContactPairs, CylinderLyingOnTheGround) {
  // Radius 10, length 100, axis turned into the xy plane at 25 degrees from x.
  const auto cyl = shape(bg::CylinderShape{10, 100});
  const double yaw = 25 * std::numbers::pi / 180;
  Isometry3d at = pose({5, 6, 0}, yaw);
  at.linear() = at.linear() * Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitY()).toRotationMatrix();
  for (const double gap : {2.0, -0.75}) {
    at.translation().z() = 10 + gap;
    const auto r = bg::query_contacts({cyl}, at, {ground()}, Isometry3d::Identity(), 0);
    ASSERT_GE(r.size(), 1u) << gap;
    // A cylinder on a box takes the support functions on both sides (exact to rounding).
    const double tol = kTol;
    EXPECT_NEAR(r[0].distance, gap, tol) << gap;
    expect_near(r[0].normal, -Vector3d::UnitZ(), 1e-9);
    EXPECT_NEAR(r[0].on_a.z(), gap, tol);  // the cylinder's lowest line
    EXPECT_NEAR(r[0].on_b.z(), 0.0, kTol);  // the ground's face
    // On the line of the cylinder's bottom, within its length.
    const Vector3d axis = at.linear() * Vector3d::UnitZ();
    const Vector3d rel = r[0].on_a - at.translation();
    EXPECT_LE(std::abs(rel.dot(axis)), 50 + kTol);
  }
}

TEST(ContactPairs, MeshBoxOnMeshGround) {
  // Both as triangle meshes: a 20 mm cube 0.5 mm into a ground slab, then 4 mm above it.
  const auto cube = mesh(bt::box_mesh(20, 20, 20));       // [0, 20]^3
  const auto slab = mesh(bt::box_mesh(200, 200, 10));     // [0, 200]^2 x [0, 10]
  const Isometry3d slab_at = pose({-100, -100, -10});
  for (const double gap : {4.0, -0.5}) {
    const auto r = bg::query_contacts({cube}, pose({-10, -10, gap}, 0.3), {slab}, slab_at, 0);
    ASSERT_GE(r.size(), 1u);
    EXPECT_LE(r.size(), 4u);
    for (const auto& p : r) {
      EXPECT_NEAR(p.distance, gap, kTol);
      expect_near(p.normal, -Vector3d::UnitZ(), 1e-9);
      expect_unit(p);
    }
    if (gap < 0) {
      // The manifold spans the cube's bottom: its points are corners or on the edges
      // of the turned square, 4 of them, the area they span near the full 400 mm^2.
      EXPECT_EQ(r.size(), 4u);
    }
  }
}

TEST(ContactPairs, MeshAgainstPrimitiveEitherOrder) {
  const auto cube = mesh(bt::box_mesh(20, 20, 20));
  const Isometry3d at = pose({-10, -10, -0.3}, 0.2);
  const auto down = bg::query_contacts({cube}, at, {ground()}, Isometry3d::Identity(), 0);
  const auto up = bg::query_contacts({ground()}, Isometry3d::Identity(), {cube}, at, 0);
  ASSERT_FALSE(down.empty());
  ASSERT_FALSE(up.empty());
  for (const auto& p : down) {
    EXPECT_NEAR(p.distance, -0.3, kTol);
    expect_near(p.normal, -Vector3d::UnitZ(), 1e-9);
    EXPECT_NEAR(p.on_a.z(), -0.3, kTol);
    EXPECT_NEAR(p.on_b.z(), 0.0, kTol);
  }
  for (const auto& p : up) {
    EXPECT_NEAR(p.distance, -0.3, kTol);
    expect_near(p.normal, Vector3d::UnitZ(), 1e-9);
    EXPECT_NEAR(p.on_a.z(), 0.0, kTol);
    EXPECT_NEAR(p.on_b.z(), -0.3, kTol);
  }
}

TEST(ContactPairs, MarginReportsNearbyPairsAndTheLeastDistanceFirst) {
  // Two spheres of radius 2 on one body, 3 and 6 mm above the ground.
  const auto s1 = shape(bg::SphereShape{2}, pose({0, 0, 5}));
  const auto s2 = shape(bg::SphereShape{2}, pose({50, 0, 8}));
  const auto far = bg::query_contacts({s1, s2}, Isometry3d::Identity(), {ground()}, Isometry3d::Identity(), 2);
  ASSERT_EQ(far.size(), 1u);  // least distance 3 >= margin 2: the nearest pair only
  EXPECT_NEAR(far[0].distance, 3, kTol);
  const auto near = bg::query_contacts({s1, s2}, Isometry3d::Identity(), {ground()}, Isometry3d::Identity(), 10);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_NEAR(near[0].distance, 3, kTol);
  EXPECT_NEAR(near[1].distance, 6, kTol);
}

TEST(ContactPairs, BadInput) {
  EXPECT_THROW(bg::query_contacts({}, Isometry3d::Identity(), {ground()}, Isometry3d::Identity(), 0),
               std::invalid_argument);
  EXPECT_THROW(shape(bg::BoxShape{Vector3d(1, 0, 1)}), std::invalid_argument);
  EXPECT_THROW(shape(bg::MeshShape{std::make_shared<const bg::TriangleSoup>()}), std::invalid_argument);
}

TEST(ContactPairs, ConeAndConvexStandingInTheGround) {
  // A pointed cone (radius 10, height 30) on its base, and a convex square frustum,
  // 0.5 mm into the ground: the depth is 0.5, the normal straight down.  These pairs
  // take the support functions (convex_penetration.h): exact to rounding.
  bg::ConvexShape frustum;
  for (const double z : {0.0, 12.0})
    for (const auto& [x, y] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}})
      frustum.vertices.emplace_back((z == 0 ? 8 : 4) * x, (z == 0 ? 8 : 4) * y, z);
  frustum.faces = {{3, 2, 1, 0}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const std::vector<std::pair<bg::FclShape, double>> shapes = {
      {shape(bg::ConeShape{10, 30}), 15.0}, {shape(frustum), 0.0}};
  for (const auto& [s, lift] : shapes) {
    const auto r = bg::query_contacts({s}, pose({3, 1, lift - 0.5}, 0.2), {ground()}, Isometry3d::Identity(), 0);
    ASSERT_GE(r.size(), 1u);
    EXPECT_NEAR(r[0].distance, -0.5, kTol);
    std::printf("support functions: depth error %.3g mm\n", std::abs(r[0].distance + 0.5));
    expect_near(r[0].normal, -Vector3d::UnitZ(), kTol);
    EXPECT_NEAR(r[0].on_b.z(), 0.0, kTol);
    EXPECT_NEAR(r[0].on_a.z(), -0.5, kTol);
  }
}
