// Plane polygons of the part generator: areas, arcs, convex hulls and ear clipping.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tools/partgen/polygon2d.h"

using namespace bondsim::partgen;

namespace {
constexpr double pi = std::numbers::pi;

double triangle_area(const Polygon& p, const std::array<std::size_t, 3>& t) {
  return 0.5 * ((p[t[1]] - p[t[0]]).x() * (p[t[2]] - p[t[0]]).y() -
                (p[t[1]] - p[t[0]]).y() * (p[t[2]] - p[t[0]]).x());
}
}  // namespace

TEST(Polygon2d, SignedAreaOfASquareInBothOrientations) {
  const Polygon ccw{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signed_area(ccw), 4.0);
  const Polygon cw(ccw.rbegin(), ccw.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), -4.0);
}

TEST(Polygon2d, ArcHitsItsEndsAndQuarterPointsExactly) {
  const Polygon a = arc({1, 2}, 3.0, 0.0, pi, 4);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0], Eigen::Vector2d(4, 2));
  EXPECT_EQ(a[2], Eigen::Vector2d(1, 5));  // cos(pi/2) snapped to 0
  EXPECT_EQ(a[4], Eigen::Vector2d(-2, 2));
  for (const auto& p : a) EXPECT_NEAR((p - Eigen::Vector2d(1, 2)).norm(), 3.0, 1e-15 * 3);
}

TEST(Polygon2d, RegularPolygonAreaIsTheInscribedFormula) {
  for (int n : {3, 4, 7, 64}) {
    const Polygon p = regular_polygon({0, 0}, 2.0, n);
    ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
    // n isosceles triangles of legs r and apex angle 2 pi / n.
    EXPECT_NEAR(signed_area(p), 0.5 * n * 4.0 * std::sin(2 * pi / n), 1e-13);
  }
}

TEST(Polygon2d, ConvexHullDropsInteriorAndCollinearPoints) {
  const Polygon hull = convex_hull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {0, 1}, {2, 2}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_area(hull), 4.0);  // counter-clockwise
  // Two circles: the hull's area is the stadium's, pi r^2 + 2 r d for equal radii r and
  // centre distance d, less the polygons' shortfall from the circle (sin t / t).
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : regular_polygon({0, 0}, 1.0, 64)) pts.push_back(p);
  for (const auto& p : regular_polygon({0, 5}, 1.0, 64)) pts.push_back(p);
  const double t = 2 * pi / 64;
  EXPECT_NEAR(signed_area(convex_hull(pts)), pi * std::sin(t) / t + 2 * 5.0, 1e-12);
}

TEST(Polygon2d, EarClippingCoversANonConvexProfileExactly) {
  // The pendulum base's U profile: reflex corners at the inside of the U.
  const Polygon u{{-15, 0}, {-10.84, 0}, {-10.84, 35}, {10.84, 35},
                  {10.84, 0}, {15, 0},    {15, 40},     {-15, 40}};
  const auto tris = triangulate(u);
  ASSERT_EQ(tris.size(), u.size() - 2);
  double sum = 0.0;
  for (const auto& t : tris) {
    const double a = triangle_area(u, t);
    EXPECT_GT(a, 0.0);  // none flipped, none degenerate
    sum += a;
  }
  EXPECT_NEAR(sum, signed_area(u), 1e-12 * signed_area(u));
  EXPECT_NEAR(sum, 30.0 * 40.0 - 21.68 * 35.0, 1e-9);
}

TEST(Polygon2d, EarClippingKeepsAClockwiseLoopClockwise) {
  Polygon p = regular_polygon({0, 0}, 1.0, 9);
  std::reverse(p.begin(), p.end());
  for (const auto& t : triangulate(p)) EXPECT_LT(triangle_area(p, t), 0.0);
}

TEST(Polygon2d, SelfIntersectingLoopIsRejected) {
  const Polygon bowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}, {-1, 1}};
  EXPECT_THROW((void)triangulate(bowtie), std::invalid_argument);
  EXPECT_THROW((void)triangulate(Polygon{{0, 0}, {1, 0}}), std::invalid_argument);
}
