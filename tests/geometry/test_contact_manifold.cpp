// The manifold reduction on its own: deepest first, then the most spread-out points,
// coinciding and collinear points given once.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "geometry/collision/manifold.h"

namespace bg = bondsim::geometry;
using Eigen::Vector3d;

namespace {

bg::ContactPoint at(double x, double y, double distance) {
  bg::ContactPoint p;
  p.distance = distance;
  p.on_a = Vector3d(x, y, 0);
  p.on_b = Vector3d(x, y, 0);
  p.normal = -Vector3d::UnitZ();
  return p;
}

}  // namespace

TEST(ContactManifold, AGridOfPointsGivesItsFourCornersDeepestFirst) {
  std::vector<bg::ContactPoint> points;
  // A 5 x 5 grid over [0, 4]^2, the point (2, 2) deepest; the corners are the four
  // points spanning the largest area.
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) points.push_back(at(i, j, i == 2 && j == 2 ? -0.2 : -0.1));
  const auto m = bg::reduce_manifold(points);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].on_a, Vector3d(2, 2, 0));
  EXPECT_DOUBLE_EQ(m[0].distance, -0.2);
  // After the deepest centre: the farthest (a corner), then the triangle and
  // quadrilateral of largest area from there.
  std::set<std::pair<double, double>> rest;
  for (std::size_t i = 1; i < 4; ++i) rest.insert({m[i].on_a.x(), m[i].on_a.y()});
  EXPECT_EQ(rest.size(), 3u);
  for (const auto& [x, y] : rest) {
    EXPECT_TRUE(x == 0 || x == 4) << x;
    EXPECT_TRUE(y == 0 || y == 4) << y;
  }
}

TEST(ContactManifold, EqualDepthSquareKeepsAllFourCorners) {
  const std::vector<bg::ContactPoint> corners = {at(1, 1, -0.1), at(1, -1, -0.1), at(-1, -1, -0.1),
                                                 at(-1, 1, -0.1), at(0, 0, -0.1), at(0.5, 0, -0.1)};
  const auto m = bg::reduce_manifold(corners);
  ASSERT_EQ(m.size(), 4u);
  for (const auto& p : m) EXPECT_EQ(p.on_a.cwiseAbs(), Vector3d(1, 1, 0)) << p.on_a.transpose();
}

TEST(ContactManifold, CoincidingAndCollinearPointsAreGivenOnce) {
  EXPECT_EQ(bg::reduce_manifold({at(1, 1, -0.1), at(1, 1, -0.1), at(1, 1, -0.1)}).size(), 1u);
  // Three points on a line: the ends, the middle adds no area.
  const auto m = bg::reduce_manifold({at(0, 0, -0.1), at(1, 0, -0.1), at(2, 0, -0.1)});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1].on_a, Vector3d(2, 0, 0));
  EXPECT_TRUE(bg::reduce_manifold({}).empty());
}

TEST(ContactManifold, AtMostTheRequestedCount) {
  std::vector<bg::ContactPoint> points;
  for (int i = 0; i < 10; ++i) points.push_back(at(std::cos(i), std::sin(i), -0.01 * i));
  EXPECT_EQ(bg::reduce_manifold(points, 2).size(), 2u);
  EXPECT_EQ(bg::reduce_manifold(points, 8).size(), 4u);
  EXPECT_DOUBLE_EQ(bg::reduce_manifold(points)[0].distance, -0.09);
}
