#pragma once
// The script's shapes as exact collision geometry (geometry/collision/collision_shape.h),
// beside the meshes that are drawn: cube -> box, cylinder -> cylinder, sphere ->
// sphere, pointed cone -> cone; a truncated cone and a convex prism -> a convex
// polyhedron (the truncated cone with the drawn mesh's `resolution` sides, the only
// approximation); a non-convex prism and a module -> a triangle mesh.  The script's
// placement conventions (primitives.h: a cube's corner at the origin, a cylinder from
// z = 0 to z = length) go into the shape's local transform.

#include <memory>

#include "geometry/collision/collision_shape.h"
#include "geometry/meshfile/triangle_soup.h"
#include "visual/script/ast.h"

namespace bondsim::visual {

geometry::CollisionShape collision_shape(const ast::Cube& c);
geometry::CollisionShape collision_shape(const ast::Cylinder& c);
geometry::CollisionShape collision_shape(const ast::Sphere& s);
geometry::CollisionShape collision_shape(const ast::Cone& c);
geometry::CollisionShape collision_shape(const ast::Prism& p);
geometry::CollisionShape collision_shape(const ast::Module& m);

// A drawn mesh as a triangle soup with bit-identical positions welded into one vertex
// (the drawn meshes split corners for flat shading), so that a closed surface has
// shared edges.
std::shared_ptr<const geometry::TriangleSoup> welded_soup(const Mesh& mesh, const std::string& source);

}  // namespace bondsim::visual
