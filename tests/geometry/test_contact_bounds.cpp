// The bounds the support-function contact certifies its answers with
// (geometry/collision/point_depth.h; the segment's against hand geometry) and the exact mesh-box contact
// (mesh_box_contact.h), each against an independent computation: point depths and
// distances against the nearest of many points sampled on the shape's surface, and the
// per-triangle contacts of a mesh in a box against convex_contact (the general
// support-function code) on each triangle as a convex polyhedron.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <fcl/geometry/bvh/BVH_model.h>

#include "geometry/collision/convex_penetration.h"
#include "geometry/collision/fcl_shape.h"
#include "geometry/collision/mesh_box_contact.h"
#include "geometry/collision/pair_query.h"
#include "geometry/collision/point_depth.h"
#include "tests/geometry/test_meshes.h"

namespace bg = bondsim::geometry;
namespace bt = bondsim::testing;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;

// Points on the surface of a cylinder (radius r, length l) or a cone (base radius r,
// length l), centred, axis z: a grid of `n` x `n` over the side and the caps.
std::vector<Vector3d> surface(bool cone, double r, double l, int n) {
  std::vector<Vector3d> out;
  const double h = 0.5 * l;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double t = 2 * kPi * i / n, s = static_cast<double>(j) / n;
      const Vector3d radial(std::cos(t), std::sin(t), 0);
      if (cone) {
        out.push_back((1 - s) * r * radial + Vector3d(0, 0, -h + s * l));  // side
        out.push_back(s * r * radial + Vector3d(0, 0, -h));                 // base
      } else {
        out.push_back(r * radial + Vector3d(0, 0, -h + s * l));
        out.push_back(s * r * radial + Vector3d(0, 0, -h));
        out.push_back(s * r * radial + Vector3d(0, 0, h));
      }
    }
  return out;
}

double nearest(const std::vector<Vector3d>& points, const Vector3d& x) {
  double d = 1e300;
  for (const auto& p : points) d = std::min(d, (p - x).norm());
  return d;
}

}  // namespace

TEST(PointBounds, AgainstTheNearestSampledSurfacePoint) {
  // 360 x 360 samples: a surface point is within the grid spacing, max(2 pi r, l) / 360
  // = 0.17 mm here, of a sample, so the sampled distance is at most that above the true
  // one, never below it (0.25 allowed).
  const int n = 360;
  const double r = 10, l = 30, grid = 0.25;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-25, 25);
  for (const bool cone : {false, true}) {
    const bg::ShapeGeometry shape = cone ? bg::ShapeGeometry(bg::ConeShape{r, l}) : bg::CylinderShape{r, l};
    const auto points = surface(cone, r, l, n);
    for (int k = 0; k < 60; ++k) {
      const Vector3d x(u(rng), u(rng), u(rng));
      const double sampled = nearest(points, x);
      const double depth = bg::point_depth(shape, x), distance = bg::point_distance(shape, x);
      if (depth > 0) {
        EXPECT_EQ(distance, 0.0);
        EXPECT_LE(depth, sampled + 1e-12) << x.transpose();
        EXPECT_GE(depth, sampled - grid) << x.transpose();
      } else {
        EXPECT_LE(distance, sampled + 1e-12) << x.transpose();
        EXPECT_GE(distance, sampled - grid) << x.transpose();
      }
    }
  }
  // The box: inside, the least distance to the six face planes; outside, to the box.
  const bg::BoxShape box{Vector3d(4, 6, 10)};
  EXPECT_NEAR(bg::point_depth(box, Vector3d(1.5, 0, 0)), 0.5, 1e-15);
  EXPECT_NEAR(bg::point_distance(box, Vector3d(5, 6, 5)), std::sqrt(9.0 + 9.0), 1e-15);
  EXPECT_NEAR(bg::point_depth(bg::SphereShape{2}, Vector3d(0, 1, 0)), 1.0, 1e-15);
  // A rod's end 80 mm into a 100 mm slab: its end point is 20 mm from the far face, but
  // the rod, reaching 150 mm above the slab, leaves it only upwards (80 mm); tilted by
  // t about x, the same end at the same height needs the vertical 80 mm or less along
  // the slab's faces' normals (no sideways way out in a 1000 mm slab).
  const bg::BoxShape slab{Vector3d(1000, 1000, 100)};
  EXPECT_NEAR(bg::point_depth(slab, Vector3d(0, 0, -30)), 20.0, 1e-12);
  EXPECT_NEAR(bg::segment_depth(slab, Vector3d(0, 0, -30), Vector3d(0, 0, 200)), 80.0, 1e-12);
  EXPECT_NEAR(bg::segment_depth(slab, Vector3d(3, 4, -30), Vector3d(3, 4 + 230 * std::tan(0.3), 200)), 80.0, 1e-12);
  EXPECT_EQ(bg::segment_depth(slab, Vector3d(0, 0, 60), Vector3d(0, 0, 200)), 0.0);  // above the slab
}

TEST(MeshBoxContact, EachTriangleAsConvexContactGivesIt) {
  // A 16-sided prism mesh (r 8, h 20), turned and 1.5 mm into the ground, both as side
  // A and as side B: every intersecting triangle's contact equals convex_contact's on
  // that triangle (a convex polyhedron of one face each way) and the box, within 1e-9
  // mm (both are exact for two polytopes; measured differences are rounding).
  const bg::TriangleSoup soup = bt::prism_mesh(16, 8, 20);
  bg::CollisionShape mesh_shape;
  mesh_shape.geometry = bg::MeshShape{std::make_shared<const bg::TriangleSoup>(soup)};
  mesh_shape.source = "prism";
  const bg::FclShape mesh = bg::make_fcl_shape(mesh_shape);
  const auto& bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*mesh.geometry);
  const Vector3d size(1000, 1000, 100);
  Isometry3d ground = Isometry3d::Identity();
  ground.translation() = Vector3d(0, 0, -50);
  Isometry3d at = Isometry3d::Identity();
  at.linear() = Eigen::AngleAxisd(0.6, Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  double lowest = 1e300;
  for (const auto& p : soup.positions) lowest = std::min(lowest, (at * p).z());
  at.translation().z() = -lowest - 1.5;
  for (const bool mesh_is_a : {true, false}) {
    const auto contacts = bg::mesh_box_contacts(bvh, at, size, ground, mesh_is_a);
    int expected = 0;
    double deepest = 0;
    for (const auto& t : soup.triangles) {
      bg::ConvexShape tri;
      for (const auto i : t) tri.vertices.push_back(at * soup.positions[i]);
      tri.faces = {{0, 1, 2}, {2, 1, 0}};
      const bg::ShapeGeometry tg = tri, box = bg::BoxShape{size};
      const auto p = mesh_is_a ? bg::convex_contact(tg, Isometry3d::Identity(), box, ground)
                               : bg::convex_contact(box, ground, tg, Isometry3d::Identity());
      if (!(p.distance < 0)) continue;
      ++expected;
      deepest = std::min(deepest, p.distance);
      bool found = false;
      for (const auto& c : contacts)
        found = found || (std::abs(c.distance - p.distance) < 1e-9 && (c.normal - p.normal).norm() < 1e-9 &&
                          (c.on_a - c.on_b - (p.on_a - p.on_b)).norm() < 1e-9);
      EXPECT_TRUE(found) << "triangle depth " << -p.distance;
    }
    EXPECT_EQ(static_cast<int>(contacts.size()), expected);
    EXPECT_NEAR(deepest, -1.5, 1e-9);  // the lowest corner
  }
}

namespace {

// Every contact of the prism mesh placed at `at` in the box of `size` at `box_at`
// against convex_contact on each triangle as a convex polyhedron (as above), within
// 1e-9 mm, both sides; returns the number of contacts.
int expect_each_triangle_as_convex_contact(const bg::TriangleSoup& soup, const Isometry3d& at, const Vector3d& size,
                                           const Isometry3d& box_at) {
  bg::CollisionShape mesh_shape;
  mesh_shape.geometry = bg::MeshShape{std::make_shared<const bg::TriangleSoup>(soup)};
  mesh_shape.source = "prism";
  const bg::FclShape mesh = bg::make_fcl_shape(mesh_shape);
  const auto& bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*mesh.geometry);
  int count = 0;
  for (const bool mesh_is_a : {true, false}) {
    const auto contacts = bg::mesh_box_contacts(bvh, at, size, box_at, mesh_is_a);
    int expected = 0;
    for (const auto& t : soup.triangles) {
      bg::ConvexShape tri;
      for (const auto i : t) tri.vertices.push_back(at * soup.positions[i]);
      tri.faces = {{0, 1, 2}, {2, 1, 0}};
      const bg::ShapeGeometry tg = tri, box = bg::BoxShape{size};
      const auto p = mesh_is_a ? bg::convex_contact(tg, Isometry3d::Identity(), box, box_at)
                               : bg::convex_contact(box, box_at, tg, Isometry3d::Identity());
      if (!(p.distance < 0)) continue;
      ++expected;
      bool found = false;
      for (const auto& c : contacts)
        found = found || (std::abs(c.distance - p.distance) < 1e-9 && (c.normal - p.normal).norm() < 1e-9 &&
                          (c.on_a - c.on_b - (p.on_a - p.on_b)).norm() < 1e-9);
      EXPECT_TRUE(found) << "triangle depth " << -p.distance;
    }
    EXPECT_EQ(static_cast<int>(contacts.size()), expected);
    count += expected;
  }
  return count;
}

}  // namespace

TEST(MeshBoxContact, EachTriangleAsConvexContactDeepAndInASmallBox) {
  // Where the box's face normals decide every triangle's depth (a mesh inside the box
  // well away from its sides) the contacts take the face overlaps only; elsewhere all 13
  // axes.  Both against convex_contact per triangle: the prism 14 mm into a 20 mm slab
  // (past its middle, so either face may be the nearer way out), and piercing a turned
  // 12 x 10 x 9 box smaller than itself (the box's edges and corners inside triangles).
  const bg::TriangleSoup soup = bt::prism_mesh(16, 8, 20);
  Isometry3d at = Isometry3d::Identity();
  at.linear() = Eigen::AngleAxisd(0.6, Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  double lowest = 1e300;
  for (const auto& p : soup.positions) lowest = std::min(lowest, (at * p).z());
  at.translation().z() = -lowest - 14;
  Isometry3d slab = Isometry3d::Identity();
  slab.translation() = Vector3d(0, 0, -10);
  EXPECT_GT(expect_each_triangle_as_convex_contact(soup, at, Vector3d(1000, 1000, 20), slab), 0);
  Isometry3d small = Isometry3d::Identity();
  small.linear() = Eigen::AngleAxisd(0.9, Vector3d(-1, 0.4, 2).normalized()).toRotationMatrix();
  small.translation() = at * Vector3d(1, -2, 9);
  EXPECT_GT(expect_each_triangle_as_convex_contact(soup, at, Vector3d(12, 10, 9), small), 0);
}

TEST(MeshBoxContact, DistanceProvenByAFace) {
  // The prism mesh turned and raised so that its lowest vertex is `gap` above the
  // ground: the distance is the gap, from that vertex straight down (hand geometry),
  // within 1e-9 mm; through query_contacts the same, mesh as A.  Over the ground's edge
  // (the lowest vertex beyond the face) the face proves nothing and FCL's distance
  // answers instead.
  const bg::TriangleSoup soup = bt::prism_mesh(16, 8, 20);
  bg::CollisionShape mesh_shape;
  mesh_shape.geometry = bg::MeshShape{std::make_shared<const bg::TriangleSoup>(soup)};
  mesh_shape.source = "prism";
  const bg::FclShape mesh = bg::make_fcl_shape(mesh_shape);
  const auto& bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*mesh.geometry);
  bg::CollisionShape ground_shape;
  ground_shape.geometry = bg::BoxShape{Vector3d(1000, 1000, 100)};
  ground_shape.local.translation() = Vector3d(0, 0, -50);
  ground_shape.source = "ground";
  const bg::FclShape ground = bg::make_fcl_shape(ground_shape);
  for (const double angle : {0.0, 0.4, 1.3})
    for (const double gap : {1e-6, 0.5, 30.0}) {
      Isometry3d at = Isometry3d::Identity();
      at.linear() = Eigen::AngleAxisd(angle, Vector3d(1, -2, 0.3).normalized()).toRotationMatrix();
      double lowest = 1e300;
      for (const auto& p : soup.positions) lowest = std::min(lowest, (at * p).z());
      at.translation() = Vector3d(40, -70, gap - lowest);
      // The witness on the mesh: one of its vertices at the gap (unturned, the whole
      // bottom is), its foot straight below on the ground's face.
      auto a_lowest_vertex = [&](const Vector3d& x) {
        bool found = false;
        for (const auto& p : soup.positions) found = found || (at * p - x).norm() < 1e-9;
        return found && std::abs(x.z() - gap) < 1e-9;
      };
      bg::ContactPoint p;
      ASSERT_TRUE(bg::mesh_box_distance_by_face(bvh, at, Vector3d(1000, 1000, 100), ground_shape.local, true, p));
      EXPECT_NEAR(p.distance, gap, 1e-9);
      EXPECT_TRUE(a_lowest_vertex(p.on_a)) << p.on_a.transpose();
      EXPECT_LT((p.on_b - Vector3d(p.on_a.x(), p.on_a.y(), 0)).norm(), 1e-9);
      EXPECT_LT((p.normal + Vector3d::UnitZ()).norm(), 1e-15);
      bg::ContactPoint q;
      ASSERT_TRUE(bg::mesh_box_distance_by_face(bvh, at, Vector3d(1000, 1000, 100), ground_shape.local, false, q));
      EXPECT_LT((q.normal - Vector3d::UnitZ()).norm(), 1e-15);
      EXPECT_TRUE(a_lowest_vertex(q.on_b)) << q.on_b.transpose();
      const auto r = bg::query_contacts({mesh}, at, {ground}, Isometry3d::Identity(), 0);
      ASSERT_EQ(r.size(), 1u);
      EXPECT_NEAR(r[0].distance, gap, 1e-9);
    }
  // Beyond the ground's edge x = 500, 3 mm above its top and 4 mm out: no proof by the
  // face; the query's distance (FCL's) is from the lowest corner to the edge, 5 mm.
  Isometry3d out = Isometry3d::Identity();
  out.translation() = Vector3d(500 + 4 + 8, 0, 3);  // the prism's corner at x = +8
  bg::ContactPoint p;
  EXPECT_FALSE(bg::mesh_box_distance_by_face(bvh, out, Vector3d(1000, 1000, 100), ground_shape.local, true, p));
  const auto r = bg::query_contacts({mesh}, out, {ground}, Isometry3d::Identity(), 0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].distance, 5.0, 1e-9);
}
