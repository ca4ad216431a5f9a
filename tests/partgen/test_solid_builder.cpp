// The generator's solids: every prism, box and cylinder is a closed, outward shell
// with the volume of its profile times its length, in any profile plane.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/mass/mesh_mass_properties.h"
#include "geometry/topology/mesh_topology.h"
#include "tools/partgen/solid_builder.h"

using namespace bondsim::partgen;
using bondsim::geometry::TriangleSoup;
using bondsim::geometry::closed_shells;
using bondsim::geometry::mass_properties;

namespace {
constexpr double pi = std::numbers::pi;
// Exact polyhedra: only double rounding is left (see tests/multibody).
constexpr double kExact = 1e-12;
}  // namespace

TEST(SolidBuilder, PrismInEveryPlaneAndOrientationIsClosedWithAreaTimesLength) {
  const Polygon u{{-15, 0}, {-10.84, 0}, {-10.84, 35}, {10.84, 35},
                  {10.84, 0}, {15, 0},    {15, 40},     {-15, 40}};
  const Polygon reversed(u.rbegin(), u.rend());
  const double area = 30.0 * 40.0 - 21.68 * 35.0;
  ProfilePlane left_handed = plane_xz();
  left_handed.axis = -left_handed.axis;
  for (const ProfilePlane& plane : {plane_xy(), plane_xz(), plane_yz(), left_handed}) {
    for (const Polygon* profile : {&u, &reversed}) {
      TriangleSoup s;
      add_prism(s, *profile, plane, 2.0, 22.0);
      ASSERT_EQ(closed_shells(s).size(), 1u);
      const auto m = mass_properties(s, 1.0);  // throws if the shell faced inward
      EXPECT_NEAR(m.volume, area * 20.0, kExact * area * 20.0);
      // The centre lies 12 along the axis: the middle of [2, 22].
      EXPECT_NEAR(m.com.dot(plane.axis), 12.0, 1e-9);
    }
  }
}

TEST(SolidBuilder, BoxHasItsCornersAndVolume) {
  TriangleSoup s;
  add_box(s, {-1, 2, 3}, {4, 5, 9});
  const auto m = mass_properties(s, 1.0);
  EXPECT_NEAR(m.volume, 5.0 * 3.0 * 6.0, kExact * 90);
  EXPECT_TRUE(m.com.isApprox(Eigen::Vector3d(1.5, 3.5, 6.0), kExact));
}

TEST(SolidBuilder, CylinderAlongEachAxisIsTheInscribedPrism) {
  for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
    TriangleSoup s;
    add_cylinder(s, axis, {10, 20, 30}, 4.0, 24, -5.0, 7.0);
    const auto m = mass_properties(s, 1.0);
    const double area = 0.5 * 24 * 16.0 * std::sin(2 * pi / 24);
    EXPECT_NEAR(m.volume, area * 12.0, kExact * area * 12);
    Eigen::Vector3d want(10, 20, 30);
    want[static_cast<int>(axis)] = 1.0;  // middle of [-5, 7] along the axis
    EXPECT_TRUE(m.com.isApprox(want, 1e-12)) << m.com.transpose();
  }
}

TEST(SolidBuilder, EmptyExtentIsRejected) {
  TriangleSoup s;
  EXPECT_THROW(add_box(s, {0, 0, 1}, {1, 1, 1}), std::invalid_argument);
}
