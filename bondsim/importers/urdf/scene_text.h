#pragma once
// The scene script of a kinematic tree (docs/scene-language.md): the root frame is the
// base link's frame, in mm; script joint k is the model's independent joint k; visual
// meshes become parts (STL files written beside the script, in parts/, in metres with
// the URDF scale applied: `Part NAME scale 1000`); boxes, cylinders and spheres become
// the language's shapes; one colour per body (its first visual's material); one Probe
// per leaf link at the link frame's origin, named after the link.
//
// A script joint turns about x, y or z of its frame: a joint whose axis is not +x, +y or
// +z gets a frame turned so that its +z is the axis (the rotation goes into the joint's
// offset and the inverse into the placement of the body's geometry).  The language
// describes a serial chain (joint k moves everything after it), so a tree that branches
// at movable joints has no script: a SourceError at the joint that leaves the chain.
// A floating joint (a free base) is six script joints: slides along x, y, z, then turns
// about z, y, x (yaw, pitch, roll: R = Rz Ry Rx), which the model sends.
// The script's joints are the chain's movable joints from the root: the independent
// ones and, where the URDF has them, its mimic joints (the model sends their values,
// which follow the leader; the language has no joint that follows another).

#include <filesystem>
#include <string>
#include <vector>

#include "bondsim/importers/urdf/kinematic_tree.h"
#include "bondsim/importers/urdf/mesh_uri.h"
#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::importers::urdf {

struct ScenePart {
  std::string name;               // the part's name; the file is parts/NAME.stl
  geometry::TriangleSoup soup;    // metres, URDF scale applied
};

struct Scene {
  std::string text;
  std::vector<ScenePart> parts;
  std::vector<std::string> probes;  // in script order
  std::vector<std::size_t> chain;   // script joint k -> Tree::joints[chain[k-1]]
};

// Reads every visual mesh (geometry::read_mesh; a MeshFileError becomes a SourceError at
// the <mesh>).  `source` names the URDF in the header comment.
Scene scene_text(const Tree& tree, const std::string& system_name, const MeshSearch& search,
                 const std::string& source);

}  // namespace bondsim::importers::urdf
