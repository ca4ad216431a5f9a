// Shading normals for meshes read from files: sharp edges (beyond the 30 degree feature
// angle) keep flat normals, fine facets of a round surface get the surface's normal,
// output vertices are shared where position and normal agree, scale applies.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/visual/mesh_checks.h"
#include "visual/mesh/normals.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::testing;
using Eigen::Vector3d;
using Tri = std::array<std::uint32_t, 3>;

namespace {

// A unit cube as a welded triangle list: 8 vertices, 12 outward triangles.
void unit_cube(std::vector<Vector3d>& v, std::vector<Tri>& t) {
  v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::array<std::array<std::uint32_t, 4>, 6> quads = {
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}}};
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
}

}  // namespace

TEST(Normals, CubeEdgesStaySharp) {
  std::vector<Vector3d> v;
  std::vector<Tri> t;
  unit_cube(v, t);
  const bv::Mesh m = bv::shade_with_feature_angle(v, t);
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.positions.size(), 24u);  // 8 corners x 3 faces, each face's two triangles share
  EXPECT_NEAR(bt::min_normal_agreement(m), 1.0, 1e-6);  // all flat: normal == face normal
  EXPECT_EQ(bt::closed_problem(m), "");
  EXPECT_NEAR(bt::signed_volume(m), 1.0, 1e-6);
}

TEST(Normals, FineFacetsOfACylinderAreSmoothedToTheRadialNormal) {
  // A 64-facet tube (5.6 degrees between facets, under the feature angle), open ends.
  const int n = 64;
  std::vector<Vector3d> v;
  std::vector<Tri> t;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    v.emplace_back(std::cos(a), std::sin(a), 0);
    v.emplace_back(std::cos(a), std::sin(a), 1);
  }
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
    const std::uint32_t j = (i + 1) % static_cast<std::uint32_t>(n);
    t.push_back({2 * i, 2 * j, 2 * j + 1});
    t.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  const bv::Mesh m = bv::shade_with_feature_angle(v, t, 10.0);
  EXPECT_EQ(m.positions.size(), v.size());  // one normal per vertex: fully shared
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vector3d radial(m.positions[i].x(), m.positions[i].y(), 0);
    // The vertex touches one triangle of one facet and two of the other, but the angles
    // there add to 90 degrees per facet: the angle-weighted average is radial, up to
    // float rounding.
    EXPECT_NEAR((m.normals[i].cast<double>() - radial.normalized()).norm(), 0.0, 1e-6);
    EXPECT_NEAR(radial.norm(), 10.0, 1e-5);  // scale applied
  }
}

TEST(Normals, AFeatureAngleOfZeroGivesFlatFacets) {
  std::vector<Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}};
  std::vector<Tri> t = {{0, 1, 2}, {0, 2, 3}};
  const bv::Mesh flat = bv::shade_with_feature_angle(v, t, 1.0, 0.0);
  EXPECT_EQ(flat.positions.size(), 6u);
  const bv::Mesh smooth = bv::shade_with_feature_angle(v, t, 1.0, 30.0);
  EXPECT_EQ(smooth.positions.size(), 4u);
}

TEST(Normals, DegenerateTrianglesGetAFiniteNormal) {
  std::vector<Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  std::vector<Tri> t = {{0, 1, 2}, {0, 1, 3}};  // the first has no area
  const bv::Mesh m = bv::shade_with_feature_angle(v, t);
  for (const auto& nrm : m.normals) {
    EXPECT_TRUE(nrm.allFinite());
    EXPECT_NEAR(nrm.norm(), 1.0, 1e-6);
  }
  EXPECT_THROW(bv::shade_with_feature_angle(v, {{0, 1, 9}}), std::invalid_argument);
}
