// The shipped-parts test's independent checker: ray winding numbers must see an
// overlap, an inward shell and the volume of a union, or its silence proves nothing.

#include <gtest/gtest.h>

#include "tests/partgen/ray_winding.h"
#include "tools/partgen/solid_builder.h"

using bondsim::geometry::TriangleSoup;
using bondsim::partgen::add_box;
using bondsim::testing::cast_rays;
using bondsim::testing::winding_at;

TEST(RayWinding, TouchingBoxesAreNoOverlapAndAddUp) {
  TriangleSoup s;
  add_box(s, {0, 0, 0}, {10, 10, 10});
  add_box(s, {10, 2, 2}, {14, 8, 8});  // against the first box's x = 10 face
  for (int axis = 0; axis < 3; ++axis) {
    const auto c = cast_rays(s, axis, 64);
    EXPECT_TRUE(c.ends_outside);
    // The shared face's depth comes out of a barycentric interpolation, exact to a few
    // ulps of 10: touching, not overlapping.
    EXPECT_LT(c.longest_overlap, 1e-12);
    // The footprint's outer edges fall on the grid's, so the midpoint rule errs only in
    // cells cut by the small box's outline (perimeter <= 24, cells >= 10/64 wide: at
    // most 24 / (10/64) + 8 = 162 cells), each by at most its area (<= 14/64 x 10/64)
    // times the largest jump in depth (10).
    EXPECT_NEAR(c.inside_volume, 1000.0 + 144.0, 162 * (14.0 / 64) * (10.0 / 64) * 10);
  }
  EXPECT_EQ(winding_at(s, {12, 5, 5}), 1);
  EXPECT_EQ(winding_at(s, {12, 1, 5}), 0);
}

TEST(RayWinding, OverlappingBoxesAreSeen) {
  TriangleSoup s;
  add_box(s, {0, 0, 0}, {10, 10, 10});
  add_box(s, {7, 2, 2}, {14, 8, 8});  // 3 units deep into the first
  const auto c = cast_rays(s, 0, 64);
  EXPECT_NEAR(c.longest_overlap, 3.0, 1e-12);
  EXPECT_EQ(winding_at(s, {8, 5, 5}), 2);
}

TEST(RayWinding, InwardShellIsSeen) {
  TriangleSoup s;
  add_box(s, {0, 0, 0}, {1, 2, 3});
  for (auto& t : s.triangles) std::swap(t[1], t[2]);
  const auto c = cast_rays(s, 2, 16);
  EXPECT_NEAR(c.longest_negative, 3.0, 1e-12);
  EXPECT_EQ(winding_at(s, {0.5, 1, 1}), -1);
}

TEST(RayWinding, RayThroughSharedEdgesAndCornersCountsOnce) {
  // The query runs exactly along the box's vertical edges and through its corners:
  // the perturbation rule must give one crossing per face, not zero or two.
  TriangleSoup s;
  add_box(s, {0, 0, 0}, {2, 2, 2});
  EXPECT_EQ(winding_at(s, {1, 1, 1}), 1);   // through the caps' diagonal
  EXPECT_EQ(winding_at(s, {0, 0, 1}), winding_at(s, {1e-9, 1e-9, 1}));
  EXPECT_EQ(winding_at(s, {2, 2, 1}), winding_at(s, {2 + 1e-9, 2 + 1e-9, 1}));
}
