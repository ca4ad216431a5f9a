#pragma once
// The seven bodies of the ABB IRB 1600-6/1.2 for the paper's Table 4 script, in
// millimetres, each drawn in robot world coordinates at the zero pose (z up, x forward
// along the arm at zero pose, the paper's convention; the script shifts each body by
// minus its joint frame's origin).  Kinematic landmarks they are built around:
//   joint 1: the z axis;          joint 2: axis y through (150, 0, 486.5);
//   joint 3: axis y through (150, 0, 961.5);
//   joints 4 and 6: the x axis through (0, 0, 961.5); joint 5: axis y through the wrist
//   centre (750, 0, 961.5); the flange face is the plane x = 815.
// Shapes follow the real robot's layout (base and turret heavy; the upper arm beside
// the shoulder gearbox; the elbow housing carrying the forearm tube and a rear motor;
// the wrist held in a fork) with simple solids: see docs/parts.md.

#include <string>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::partgen {

geometry::TriangleSoup irb1600_body0();  // base on the floor
geometry::TriangleSoup irb1600_body1();  // turret (joint 1, about z)
geometry::TriangleSoup irb1600_body2();  // upper arm (joint 2, about y)
geometry::TriangleSoup irb1600_body3();  // elbow housing (joint 3, about y)
geometry::TriangleSoup irb1600_body4();  // forearm tube and wrist fork (joint 4, about x)
geometry::TriangleSoup irb1600_body5();  // wrist (joint 5, about y)
geometry::TriangleSoup irb1600_body6();  // flange (joint 6, about x)

}  // namespace bondsim::partgen
