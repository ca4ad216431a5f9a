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
// offset and the inverse into the placement of the body's geometry).  The script's
// joints are the tree's movable joints in URDF order, except that a joint comes after
// the joint that moves its parent body and a mimic joint after its leader; a joint that
// does not hang on the body of the joint before it gets `on m`, a mimic joint
// `follows j times A plus B` (A and B converted to degrees and mm), so the pose holds the
// independent joints only.  A mimic joint carrying its own leader has no script: a
// SourceError at it.  A floating joint (a free base) is six script joints: slides along
// x, y, z, then turns about z, y, x (yaw, pitch, roll: R = Rz Ry Rx), which the model sends.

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
  // The joints the pose holds values for, in script order (Tree::joints indices): the
  // independent joints and a floating joint (six values).
  std::vector<std::size_t> pose_joints;
};

// Reads every visual mesh (geometry::read_mesh; a MeshFileError becomes a SourceError at
// the <mesh>).  `source` names the URDF in the header comment.
Scene scene_text(const Tree& tree, const std::string& system_name, const MeshSearch& search,
                 const std::string& source);

}  // namespace bondsim::importers::urdf
