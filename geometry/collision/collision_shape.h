#pragma once
// The collision geometry of a body as exact data: what the contact queries see, kept
// beside the faceted meshes the renderer draws.  Each shape is centred the way the
// collision library expects (FCL: boxes, spheres, cylinders and cones centred at their
// own origin, axis z), and `local` places it in the body frame; the script's own
// conventions (a cube with a corner at the origin, a cylinder from z = 0 to z = length)
// are folded into `local` by whoever builds the shape.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::geometry {

struct BoxShape {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full edge lengths, centred
};
struct SphereShape {
  double radius = 0;
};
struct CylinderShape {  // axis z, from -length/2 to +length/2
  double radius = 0;
  double length = 0;
};
struct ConeShape {  // axis z, base circle at -length/2, apex at +length/2
  double radius = 0;
  double length = 0;
};
// A convex polyhedron: its vertices and its faces (vertex indices, counter-clockwise
// seen from outside).  The caller guarantees convexity.
struct ConvexShape {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
};
// A triangle mesh (a part, a non-convex prism, a module).  Shared: a part used by many
// bodies is stored once.  Closedness is checked where a mesh enters a contact pair.
struct MeshShape {
  std::shared_ptr<const TriangleSoup> soup;
};

using ShapeGeometry =
    std::variant<BoxShape, SphereShape, CylinderShape, ConeShape, ConvexShape, MeshShape>;

struct CollisionShape {
  ShapeGeometry geometry;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // shape frame in the body frame
  std::string source;  // what the script called it ("cube T0000174", "part Base"), for messages
};

}  // namespace bondsim::geometry
