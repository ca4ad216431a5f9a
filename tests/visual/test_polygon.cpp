// Polygon validation and ear-clipping triangulation (the prism's caps): triangles
// cover the polygon's area exactly, stay inside it, wind counter-clockwise; self-crossing,
// repeated-corner and flat polygons are rejected with the reason.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "visual/mesh/polygon.h"

namespace bv = bondsim::visual;
using Eigen::Vector2d;
using Polygon = std::vector<Vector2d>;

namespace {

double triangle_area2(const Polygon& p, const std::array<int, 3>& t) {
  const Vector2d a = p[static_cast<std::size_t>(t[0])], b = p[static_cast<std::size_t>(t[1])],
                 c = p[static_cast<std::size_t>(t[2])];
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Point-in-polygon by ray crossing, independent of the ear clipper.
bool inside(const Polygon& p, const Vector2d& q) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
        q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x())
      in = !in;
  return in;
}

void expect_covers(const Polygon& p) {
  bv::check_simple_polygon(p);
  const auto tris = bv::triangulate_polygon(p);
  EXPECT_EQ(tris.size(), p.size() - 2);
  double sum = 0.0;
  for (const auto& t : tris) {
    const double a2 = triangle_area2(p, t);
    EXPECT_GT(a2, 0.0);  // counter-clockwise, not degenerate
    sum += a2;
    const Vector2d centroid = (p[static_cast<std::size_t>(t[0])] + p[static_cast<std::size_t>(t[1])] +
                               p[static_cast<std::size_t>(t[2])]) / 3.0;
    EXPECT_TRUE(inside(p, centroid)) << centroid.transpose();
  }
  // Sums of a few products of small integers or sines: exact to rounding (1e-12 relative).
  EXPECT_NEAR(sum, bv::signed_area2(p), 1e-12 * std::abs(bv::signed_area2(p)));
}

std::string rejection(const Polygon& p) {
  try {
    bv::check_simple_polygon(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Polygon, SignedAreaIsPositiveCounterClockwise) {
  const Polygon square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(bv::signed_area2(square), 8.0);
  EXPECT_EQ(bv::signed_area2(Polygon(square.rbegin(), square.rend())), -8.0);
}

TEST(Polygon, ConvexAndNonConvexPolygonsAreCovered) {
  expect_covers({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  expect_covers({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}});                           // a notch
  expect_covers({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});  // a C
  expect_covers({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}});  // a corner on an edge
  Polygon star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 1.0 : 3.0, a = 2 * std::numbers::pi * i / 10;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  expect_covers(star);
}

TEST(Polygon, InvalidPolygonsAreRejectedWithTheReason) {
  EXPECT_EQ(rejection({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), "edges 1-2 and 3-4 cross");
  EXPECT_EQ(rejection({{0, 0}, {1, 0}, {1, 1}, {1, 0}}), "corners 2 and 4 coincide");
  EXPECT_EQ(rejection({{0, 0}, {1, 0}, {2, 0}}), "edges 1-2 and 3-1 cross");  // folds back on a line
  EXPECT_EQ(rejection({{0, 0}, {1, 0}}), "2 corners, at least 3 needed");
  // Touching itself at a corner is not simple either.
  EXPECT_EQ(rejection({{0, 0}, {4, 0}, {2, 2}, {4, 4}, {0, 4}, {2, 2}}), "corners 3 and 6 coincide");
  EXPECT_EQ(rejection({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), "edges 1-2 and 3-4 cross");
}
