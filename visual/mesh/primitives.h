#pragma once
// The script's primitive shapes as closed triangle meshes in their own frame (mm).
// Each is defined so that the paper's Table 1 means what its figures show:
//   box:      one corner at the origin, spanning +x, +y, +z;
//   cylinder: axis +z from z = 0 to z = length, circle centred on the axis;
//   cone:     like the cylinder, base diameter at z = 0, top diameter (0: a point) at
//             z = length;
//   sphere:   centred at the origin;
//   prism:    a polygon in the xy plane swept along +z from 0 to length;
//   module:   explicit vertices and polygonal faces, as given.
// `resolution` is the number of facets around the axis (the sphere uses it around z and
// half of it from pole to pole).  The first facet corner is on +x.  Flat faces get flat
// normals; round surfaces get smooth ones.  Invalid geometry (a self-crossing polygon,
// a degenerate face) throws std::invalid_argument with the reason.

#include <Eigen/Core>
#include <vector>

#include "visual/scene/scene.h"

namespace bondsim::visual {

Mesh make_box(const Eigen::Vector3d& size);
Mesh make_cylinder(double diameter, double length, int resolution);
Mesh make_cone(double base_diameter, double top_diameter, double length, int resolution);
Mesh make_sphere(double diameter, int resolution);
Mesh make_prism(const std::vector<Eigen::Vector2d>& polygon, double length);
// Faces are 0-based vertex indices, counter-clockwise seen from outside; each face is
// fanned from its first vertex, so faces must be planar and convex.
Mesh make_module(const std::vector<Eigen::Vector3d>& vertices,
                 const std::vector<std::vector<int>>& faces);

}  // namespace bondsim::visual
