#pragma once
// The impact pendulum's CAD parts for the V2 scene script (paper Table 2), in
// millimetres, each in the frame the script places it with:
//   Base     (shift x 12 y -10 euler 0 -90 0): the clevis of Table 1 (two plates, the
//            bridge joining them and the post) expressed in that frame;
//   Ground   (shift x 173.648): Table 1's ground block, its top face the plane x = 0;
//   Pendulum (body 1's frame): the pin on the z axis, the rod along +y to the tip at
//            y = 1000, rod diameter 21.84 (D = 0.02184 m of the dynamics).
// See docs/parts.md for the derivation.

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::partgen {

geometry::TriangleSoup pendulum_base();
geometry::TriangleSoup pendulum_ground();
geometry::TriangleSoup pendulum_rod();

}  // namespace bondsim::partgen
