#include "tools/partgen/solid_builder.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bondsim::partgen {
namespace {

std::uint32_t add_vertex(geometry::TriangleSoup& soup, const Eigen::Vector3d& p) {
  soup.positions.push_back(p);
  return static_cast<std::uint32_t>(soup.positions.size() - 1);
}

}  // namespace

ProfilePlane plane_xy() { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}; }
ProfilePlane plane_xz() { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()}; }
ProfilePlane plane_yz() { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()}; }

void add_prism(geometry::TriangleSoup& soup, const Polygon& profile, const ProfilePlane& plane,
               double from, double to) {
  if (!(from < to)) {
    throw std::invalid_argument("add_prism: extent [" + std::to_string(from) + ", " +
                                std::to_string(to) + "], expected from < to");
  }
  // Order the loop counter-clockwise seen from the +axis end, so that the right-hand
  // normals of the walls and of the far cap point outward.
  Polygon loop = profile;
  const double handed = plane.u.cross(plane.v).dot(plane.axis);
  if ((signed_area(loop) > 0.0) != (handed > 0.0)) std::reverse(loop.begin(), loop.end());
  const auto caps = triangulate(loop);  // same orientation as loop

  const std::size_t n = loop.size();
  std::vector<std::uint32_t> near(n), far(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = plane.origin + loop[i].x() * plane.u + loop[i].y() * plane.v;
    near[i] = add_vertex(soup, p + from * plane.axis);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = plane.origin + loop[i].x() * plane.u + loop[i].y() * plane.v;
    far[i] = add_vertex(soup, p + to * plane.axis);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    soup.triangles.push_back({near[i], near[j], far[j]});
    soup.triangles.push_back({near[i], far[j], far[i]});
  }
  for (const auto& t : caps) {
    soup.triangles.push_back({far[t[0]], far[t[1]], far[t[2]]});
    soup.triangles.push_back({near[t[0]], near[t[2]], near[t[1]]});
  }
}

void add_box(geometry::TriangleSoup& soup, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Polygon rect{{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  add_prism(soup, rect, plane_xy(), lo.z(), hi.z());
}

void add_cylinder(geometry::TriangleSoup& soup, Axis axis, const Eigen::Vector3d& on_axis,
                  double radius, int segments, double from, double to) {
  ProfilePlane plane;
  Eigen::Vector2d centre;
  switch (axis) {
    case Axis::X:
      plane = plane_yz();
      centre = {on_axis.y(), on_axis.z()};
      break;
    case Axis::Y:
      plane = plane_xz();
      centre = {on_axis.x(), on_axis.z()};
      break;
    case Axis::Z:
      plane = plane_xy();
      centre = {on_axis.x(), on_axis.y()};
      break;
  }
  add_prism(soup, regular_polygon(centre, radius, segments), plane, from, to);
}

}  // namespace bondsim::partgen
