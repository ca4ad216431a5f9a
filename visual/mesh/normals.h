#pragma once
// Per-vertex normals for a mesh read from a file (which has at most facet normals).
// A corner's normal averages the normals of the triangles around its vertex whose
// normals lie within the feature angle of its own triangle's (sharper edges stay sharp),
// each weighted by the triangle's angle at that vertex (Thuermer and Wuethrich 1998):
// unlike area weights, angle weights do not depend on how a face was cut into
// triangles, so a CAD cylinder's side shades radially whatever its triangulation.
// This is what VTK's vtkPolyDataNormals does with its default feature angle of 30
// degrees, the shading the paper's BondSimVisual showed its STL parts with.  Corners
// that end up with the same position and normal share one output vertex.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "visual/scene/scene.h"

namespace bondsim::visual {

inline constexpr double kDefaultFeatureAngleDeg = 30.0;

// `positions` welded (a vertex shared by the triangles that meet there); triangle
// corners counter-clockwise from outside.  Positions are multiplied by `scale`.
Mesh shade_with_feature_angle(const std::vector<Eigen::Vector3d>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              double scale = 1.0,
                              double feature_angle_deg = kDefaultFeatureAngleDeg);

}  // namespace bondsim::visual
