// The primitive shapes: where they sit (corner at the origin, axis along +z from 0 to
// length), their enclosed volume against the closed-form volume of the same polyhedron,
// closed and consistently wound surfaces, outward normals, triangle counts.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/visual/mesh_checks.h"
#include "visual/mesh/primitives.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::testing;
using Eigen::Vector3d;

namespace {

constexpr double pi = std::numbers::pi;

// Area of the regular n-gon inscribed in radius r: the facetted cross-section.
double ngon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * pi / n); }

// Positions are floats: relative volume error of a few float ulps (1e-6) per coordinate.
constexpr double kVolumeRel = 1e-5;

void expect_solid(const bv::Mesh& m, double volume) {
  EXPECT_EQ(bt::closed_problem(m), "");
  EXPECT_NEAR(bt::signed_volume(m), volume, kVolumeRel * volume);
  EXPECT_GT(bt::min_normal_agreement(m), 0.0);  // every stored normal on the outer side
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const auto& n : m.normals) EXPECT_NEAR(n.norm(), 1.0, 1e-6);
}

Vector3d lo(const bv::Mesh& m) {
  Vector3d v = Vector3d::Constant(1e300);
  for (const auto& p : m.positions) v = v.cwiseMin(p.cast<double>());
  return v;
}
Vector3d hi(const bv::Mesh& m) {
  Vector3d v = Vector3d::Constant(-1e300);
  for (const auto& p : m.positions) v = v.cwiseMax(p.cast<double>());
  return v;
}

}  // namespace

TEST(Primitives, BoxHasACornerAtTheOriginAndSpansPlusXYZ) {
  const auto m = bv::make_box({40, 20, 4.16});
  EXPECT_EQ(m.triangle_count(), 12u);
  expect_solid(m, 40 * 20 * 4.16);
  EXPECT_EQ(lo(m), Vector3d(0, 0, 0));
  EXPECT_TRUE(hi(m).isApprox(Vector3d(40, 20, 4.16), 1e-6));
}

TEST(Primitives, CylinderRunsAlongPlusZFromZeroToLength) {
  for (const int n : {3, 16, 100}) {
    const auto m = bv::make_cylinder(21.68, 1000, n);
    EXPECT_EQ(m.triangle_count(), static_cast<std::size_t>(4 * n - 4));  // 2n side, n-2 per cap
    expect_solid(m, ngon_area(10.84, n) * 1000);
    EXPECT_NEAR(lo(m).z(), 0.0, 0.0);
    EXPECT_NEAR(hi(m).z(), 1000.0, 0.0);
    EXPECT_NEAR(hi(m).x(), 10.84, 1e-5);  // the first corner is on +x
  }
  // Side normals are radial (smooth shading), cap normals axial.
  const auto m = bv::make_cylinder(2, 1, 8);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vector3d p = m.positions[i].cast<double>(), n = m.normals[i].cast<double>();
    const bool cap = std::abs(std::abs(n.z()) - 1) < 1e-6;
    if (!cap) {
      EXPECT_NEAR((n - Vector3d(p.x(), p.y(), 0)).norm(), 0.0, 1e-6);
    }
  }
}

TEST(Primitives, ConeAndFrustum) {
  const int n = 24;
  const auto cone = bv::make_cone(10, 0, 30, n);
  EXPECT_EQ(cone.triangle_count(), static_cast<std::size_t>(n + n - 2));
  expect_solid(cone, ngon_area(5, n) * 30 / 3);
  EXPECT_NEAR(hi(cone).z(), 30.0, 0.0);
  // Frustum: V = h/3 (A0 + A1 + sqrt(A0 A1)) for similar cross-sections.
  const double a0 = ngon_area(5, n), a1 = ngon_area(2, n);
  expect_solid(bv::make_cone(10, 4, 30, n), 30.0 / 3 * (a0 + a1 + std::sqrt(a0 * a1)));
}

TEST(Primitives, SphereIsCentredWithRadialNormals) {
  const auto m = bv::make_sphere(20, 32);
  EXPECT_EQ(bt::closed_problem(m), "");
  EXPECT_GT(bt::min_normal_agreement(m), 0.0);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.positions[i].norm(), 10.0, 1e-5);
    EXPECT_NEAR((m.normals[i] - m.positions[i] / 10.0f).norm(), 0.0, 1e-6);
  }
  // The inscribed polyhedron holds a little less than the ball: between the volumes of
  // the balls of radius r cos(pi/16) (touching its flattest facets) and r.
  const double ball = 4.0 / 3.0 * pi * 1000.0;
  EXPECT_LT(bt::signed_volume(m), ball);
  EXPECT_GT(bt::signed_volume(m), ball * std::pow(std::cos(pi / 16), 3));
  EXPECT_TRUE(lo(m).isApprox(Vector3d(-10, -10, -10), 1e-5));
}

TEST(Primitives, PrismSweepsThePolygonAlongZEitherOrientation) {
  const std::vector<Eigen::Vector2d> ell = {{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 40}, {0, 40}};
  const double area = 30 * 10 + 10 * 30;
  for (const bool reversed : {false, true}) {
    auto poly = ell;
    if (reversed) std::reverse(poly.begin(), poly.end());
    const auto m = bv::make_prism(poly, 5);
    expect_solid(m, area * 5);
    EXPECT_EQ(m.triangle_count(), 2 * (ell.size() - 2) + 2 * ell.size());
    EXPECT_EQ(hi(m), Vector3d(30, 40, 5));
  }
  EXPECT_THROW(bv::make_prism({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, 1), std::invalid_argument);
}

TEST(Primitives, ModuleFromVerticesAndFaces) {
  // The unit tetrahedron and a unit cube with quad faces.
  const std::vector<Vector3d> tv = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto tet = bv::make_module(tv, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  expect_solid(tet, 1.0 / 6.0);
  const std::vector<Vector3d> cv = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const auto cube = bv::make_module(
      cv, {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}});
  EXPECT_EQ(cube.triangle_count(), 12u);
  expect_solid(cube, 1.0);
  // Flat shading: each face's corners carry its normal.
  EXPECT_EQ(cube.normals[0], Eigen::Vector3f(0, 0, -1));
  EXPECT_THROW(bv::make_module(tv, {{0, 1, 7}}), std::invalid_argument);
}
