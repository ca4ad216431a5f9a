#include "tools/partgen/pendulum_parts.h"

#include <numbers>

#include "tools/partgen/solid_builder.h"

namespace bondsim::partgen {
namespace {
constexpr double pi = std::numbers::pi;
}

// Table 1 (model frame m: x down, y right, z out of the screen) has, for the base,
//   plates  x[-28, 12] y[-10, 10] z[10.84, 15] and z[-15, -10.84],
//   bridge  x[-28, -23] y[-10, 10] z[-10.84, 10.84],
//   post    diameter 5 on the x axis from x = -28 up to x = -48.
// The V2 placement m = (12, -10, 0) + Ry(-90) p inverts to p = (m_z, m_y + 10, 12 - m_x),
// so in the part's frame the plates span z[0, 40], the bridge z[35, 40] and the post
// z[40, 60] at (x, y) = (0, 10).  Plates and bridge are one U-shaped prism (touching
// boxes would share edges), the post a separate solid standing on it.
geometry::TriangleSoup pendulum_base() {
  geometry::TriangleSoup soup;
  soup.source = "Base";
  const Polygon u_profile{{-15.0, 0.0},   {-10.84, 0.0}, {-10.84, 35.0}, {10.84, 35.0},
                          {10.84, 0.0},   {15.0, 0.0},   {15.0, 40.0},   {-15.0, 40.0}};
  add_prism(soup, u_profile, plane_xz(), 0.0, 20.0);
  add_cylinder(soup, Axis::Z, {0.0, 10.0, 0.0}, 2.5, 16, 40.0, 60.0);
  return soup;
}

// Table 1's `cube T0000174 50 1500 500` at (shift x173.648 y-500): x[0, 50] below the
// surface x = 0 once the script shifts it by 173.648, y[-500, 1000], z[0, 500].
geometry::TriangleSoup pendulum_ground() {
  geometry::TriangleSoup soup;
  soup.source = "Ground";
  add_box(soup, {0.0, -500.0, 0.0}, {50.0, 1000.0, 500.0});
  return soup;
}

// Table 1's hub is a cylinder of diameter 24 and length 21.68 about the pin, the pin a
// cylinder of diameter 6 and length 38.  The rod (diameter 21.84) is wider than the
// hub is long, so it cannot grow out of the hub's round side without overlap; instead
// the hub is an eye: round (radius 12) on the far side of the pin, flat at y = 12
// where the rod starts.  The pin's two ends stand on the eye's faces.
geometry::TriangleSoup pendulum_rod() {
  geometry::TriangleSoup soup;
  soup.source = "Pendulum";
  constexpr double hub_radius = 12.0, hub_half = 10.84;
  constexpr double rod_radius = 21.84 / 2.0, tip = 1000.0;
  Polygon eye = arc({0.0, 0.0}, hub_radius, pi, 2.0 * pi, 16);  // the half y <= 0
  eye.emplace_back(hub_radius, hub_radius);
  eye.emplace_back(-hub_radius, hub_radius);
  add_prism(soup, eye, plane_xy(), -hub_half, hub_half);
  add_cylinder(soup, Axis::Y, Eigen::Vector3d::Zero(), rod_radius, 32, hub_radius, tip);
  add_cylinder(soup, Axis::Z, Eigen::Vector3d::Zero(), 3.0, 16, hub_half, 19.0);
  add_cylinder(soup, Axis::Z, Eigen::Vector3d::Zero(), 3.0, 16, -19.0, -hub_half);
  return soup;
}

}  // namespace bondsim::partgen
