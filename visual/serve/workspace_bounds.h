#pragma once
// Where a live co-simulation can take the scene, for framing one camera before any state
// has arrived (a rendered trajectory knows all its poses in advance; a live run does not).
// The camera must not move during the run, and the bodies must never leave the picture.
//
// The bound is a sphere in the viewer frame around the reachable workspace of the joint
// tree: one sphere per joint r hanging on the base, around the branch it carries, and
// the sphere enclosing them all.  A branch's centre c is on joint r's axis, level with
// the origin of r's first child joint (a revolute joint r turns everything after it
// about that axis, which keeps every distance from c); every point v (mm, in body k's
// frame) lies within |t_a - c| + |t_b| + ... + |t_k| + |v| of c, a, b, ..., k being the
// joints on the path from r's child a down to k and t_j joint j's offset translation,
// because rotations keep lengths; a prismatic joint adds its travel, |q_j| <= its
// `maximum` (a prismatic joint r puts c at joint r's origin).  For a chain that is
// joint 1's axis level with joint 2's origin.  The base (body 0) does not move and adds
// its own box.  The sphere holds every pose the joints can take, so it is larger than
// any one motion needs; the camera options (--distance, --target, ...) frame tighter views.

#include <string>
#include <vector>

#include "visual/render/scene_bounds.h"
#include "visual/scene/scene.h"

namespace bondsim::visual {

struct WorkspaceBounds {
  Sphere sphere;                       // viewer frame, mm
  std::vector<std::string> warnings;   // e.g. a prismatic joint without a limit
};

WorkspaceBounds reachable_workspace(const Scene& scene);

// The smallest sphere holding both spheres.
Sphere enclosing_sphere(const Sphere& a, const Sphere& b);

}  // namespace bondsim::visual
