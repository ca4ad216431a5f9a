#pragma once
// Small operations on the scene's Mesh (visual/scene/scene.h): moving a mesh into
// another frame, and checking that a mesh is well formed.

#include <Eigen/Geometry>

#include "visual/scene/scene.h"

namespace bondsim::visual {

// Positions become T * p, normals R * n: the mesh drawn in its own frame, seen from the
// frame in which T places that frame.  Rigid transforms only, so normals stay unit.
Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& T);

// Multiplies positions by s > 0; normals are unchanged (a uniform scale keeps angles).
void scale_positions(Mesh& mesh, double s);

// Throws std::logic_error if sizes or indices are inconsistent (a programming error in
// a generator or loader, never a user error).
void check_well_formed(const Mesh& mesh);

}  // namespace bondsim::visual
