#pragma once
// Where a live co-simulation can take the scene, for framing one camera before any state
// has arrived (a rendered trajectory knows all its poses in advance; a live run does not).
// The camera must not move during the run, and the bodies must never leave the picture.
//
// The bound is a sphere in the viewer frame around the reachable workspace of the joint
// chain: with O the origin of joint 1's frame, every point v (mm, in body k's frame) lies
// within |t_2| + ... + |t_k| + |v| of O, where t_j is joint j's offset translation,
// because rotations keep lengths; a prismatic joint adds its travel, |q_j| <= its
// `maximum`.  The base (body 0) does not move and adds its own box.  The sphere holds
// every pose the joints can take, so it is larger than any single motion needs; the
// render command's camera options (--distance, --target, ...) frame tighter views.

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
