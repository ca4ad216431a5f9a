// A closed triangle mesh against a sphere, a cylinder and a cone (the pairs that go
// through FCL's mesh-shape queries), apart and penetrating, either order, in a turned
// and shifted frame: the signed distance, the witness point on each surface and the unit
// normal from A to B against hand geometry.
//
// The mesh is a wedge: a right triangle with legs of 60 mm, extruded 20 mm along z, so
// its top face is one triangle and the primitive meets it at (15, 15, 20), 15 mm or more
// from every edge (no other triangle is reached, and no triangle can be slid out sideways
// by less than the depth).  The expected answers follow from the plane z = 20.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry/collision/fcl_shape.h"
#include "geometry/collision/pair_query.h"

namespace bg = bondsim::geometry;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

// The support-function answer for one triangle against a primitive, exact to rounding
// (convex_penetration.h): measured up to 6.7e-14 mm off here (distance and witness
// points, 300 mm from the origin); FCL's witness points were up to 44 mm off.
constexpr double kTol = 1e-9;

bg::FclShape make(bg::ShapeGeometry g, const Isometry3d& local = Isometry3d::Identity()) {
  bg::CollisionShape s;
  s.geometry = std::move(g);
  s.local = local;
  s.source = "test shape";
  return bg::make_fcl_shape(s);
}

// Outward triangles; the top face is the single triangle (0,0,20), (60,0,20), (0,60,20).
bg::FclShape wedge() {
  auto soup = std::make_shared<bg::TriangleSoup>();
  soup->source = "wedge";
  soup->positions = {{0, 0, 0}, {60, 0, 0}, {0, 60, 0}, {0, 0, 20}, {60, 0, 20}, {0, 60, 20}};
  soup->triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                     {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  return make(bg::MeshShape{soup});
}

Isometry3d pose(const Vector3d& t, double angle, const Vector3d& axis) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

struct Case {
  const char* name;
  bg::FclShape shape;
  // Where the primitive's frame sits in the wedge's frame for a gap (negative: depth).
  Isometry3d (*place)(double gap);
  bool line_contact;  // the cylinder lies along x: its nearest points are a segment
};

// A sphere of radius 10 over (15, 15).
Isometry3d sphere_at(double gap) { return pose({15, 15, 30 + gap}, 0, Vector3d::UnitX()); }
// A cylinder of radius 5 and length 20 lying along x, over y = 15, x in [5, 25].
Isometry3d cylinder_at(double gap) {
  return pose({15, 15, 25 + gap}, std::numbers::pi / 2, Vector3d::UnitY());
}
// A cone of radius 10 and height 30 turned over, its apex down at (15, 15).
Isometry3d cone_at(double gap) { return pose({15, 15, 35 + gap}, std::numbers::pi, Vector3d::UnitX()); }

void expect_near(const Vector3d& a, const Vector3d& b, double tol, const char* what) {
  EXPECT_LT((a - b).norm(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

}  // namespace

TEST(ContactMeshPrimitive, DistanceWitnessPointsAndNormalEitherOrder) {
  const auto mesh = wedge();
  const Case cases[] = {{"sphere", make(bg::SphereShape{10}), sphere_at, false},
                        {"cylinder", make(bg::CylinderShape{5, 20}), cylinder_at, true},
                        {"cone", make(bg::ConeShape{10, 30}), cone_at, false}};
  // The whole scene turned and shifted: frames mixed up anywhere show.
  const Isometry3d world = pose({-120, 40, 300}, 0.7, Vector3d(1, -2, 0.5));
  const Vector3d up = world.linear() * Vector3d::UnitZ();
  double worst = 0;
  for (const auto& c : cases) {
    for (const double gap : {3.0, 0.25, -0.5, -2.0}) {
      const Isometry3d at = world * c.place(gap);
      // The mesh's point on its top face, the primitive's lowest point.
      const Vector3d on_mesh = world * Vector3d(15, 15, 20);
      const Vector3d on_prim = world * Vector3d(15, 15, 20 + gap);
      for (const bool mesh_is_a : {true, false}) {
        SCOPED_TRACE(std::string(c.name) + " gap " + std::to_string(gap) + (mesh_is_a ? " mesh A" : " mesh B"));
        const auto r = mesh_is_a ? bg::query_contacts({mesh}, world, {c.shape}, at, 0)
                                 : bg::query_contacts({c.shape}, at, {mesh}, world, 0);
        ASSERT_GE(r.size(), 1u);
        if (gap > 0) {
          EXPECT_EQ(r.size(), 1u);
        }
        for (const auto& p : r) {
          EXPECT_NEAR(p.distance, gap, kTol);
          EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
          expect_near(p.normal, mesh_is_a ? up : Vector3d(-up), kTol, "normal");
          const Vector3d& m = mesh_is_a ? p.on_a : p.on_b;
          const Vector3d& q = mesh_is_a ? p.on_b : p.on_a;
          // Along a line contact any point of the segment is a witness: compare in the
          // wedge's frame, x free within the cylinder's length.
          Vector3d m_local = world.inverse() * m, q_local = world.inverse() * q;
          if (c.line_contact) {
            EXPECT_GE(m_local.x(), 5 - kTol);
            EXPECT_LE(m_local.x(), 25 + kTol);
            EXPECT_NEAR(q_local.x(), m_local.x(), kTol);
            m_local.x() = q_local.x() = 15;
          }
          expect_near(world * m_local, on_mesh, kTol, "on the mesh");
          expect_near(world * q_local, on_prim, kTol, "on the primitive");
          worst = std::max({worst, std::abs(p.distance - gap), (world * m_local - on_mesh).norm(),
                            (world * q_local - on_prim).norm()});
        }
      }
    }
  }
  std::printf("mesh against sphere, cylinder, cone: worst error %.3g mm\n", worst);
}
