#pragma once
// Closed solids appended to a triangle soup, each as its own shell with its own
// vertices, outward-oriented (counter-clockwise seen from outside).  A part is a union
// of such solids that touch but never overlap, so its mass properties are the sums of
// theirs; the caller is responsible for the "never overlap".

#include "geometry/meshfile/triangle_soup.h"
#include "tools/partgen/polygon2d.h"

namespace bondsim::partgen {

enum class Axis { X, Y, Z };

// The plane of a profile: a profile point (a, b) sits at origin + a u + b v, and the
// solid extends from there along `axis` over [from, to] (coordinates along axis).
struct ProfilePlane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

// Profile planes with their coordinates named as read: plane_xy has profile points
// (x, y) extruded along z, plane_xz (x, z) along y, plane_yz (y, z) along x.
ProfilePlane plane_xy();
ProfilePlane plane_xz();
ProfilePlane plane_yz();

// A prism: the simple polygon `profile` (either orientation) swept along the plane's
// axis from `from` to `to` (from < to).
void add_prism(geometry::TriangleSoup& soup, const Polygon& profile, const ProfilePlane& plane,
               double from, double to);

// An axis-aligned box between two corners.
void add_box(geometry::TriangleSoup& soup, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// A regular n-gon prism approximating a cylinder: axis parallel to `axis` through the
// point `on_axis` (its component along the axis is ignored), spanning [from, to] along
// it; the corners lie on the circle of `radius`.
void add_cylinder(geometry::TriangleSoup& soup, Axis axis, const Eigen::Vector3d& on_axis,
                  double radius, int segments, double from, double to);

}  // namespace bondsim::partgen
