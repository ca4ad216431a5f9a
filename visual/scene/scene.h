#pragma once
// The scene tree the visualizer builds from a script (script/ -> scene/), and the only
// thing the renderer (render/) and the probe queries see.  It is constant once built;
// a pose (joint values) is the mutable state, kept apart (see kinematics.h).
//
// Units: millimetres and degrees in the script; the scene stores millimetres and
// radians.  Frames: the viewer frame has x right, y up, z out of the screen; the
// system (model) frame is placed in it by Scene::system.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/collision/collision_shape.h"

namespace bondsim::visual {

// A triangle mesh with per-vertex normals, in the frame of the body that owns it.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // mm
  std::vector<Eigen::Vector3f> normals;    // unit, one per position
  std::vector<std::uint32_t> indices;      // 3 per triangle, counter-clockwise outside
  std::size_t triangle_count() const { return indices.size() / 3; }
};

enum class JointType { Revolute, Prismatic };

// Joint k moves body k relative to body `parent` (the scripts' `on m`; k-1 unless written),
// so the joints form a tree rooted at body 0 whose parents always come first.
struct Joint {
  int index = 0;                 // 1-based, as in the script
  int parent = 0;                // body it hangs on: 0 (the base) .. index - 1
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // frame k in body parent's frame at zero pose
  JointType type = JointType::Revolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in frame k
  double initial = 0.0;          // rad or mm
  double limit = 0.0;            // |q| <= limit; 0 = no limit given (the script's
                                 // `maximum` values must be > 0, so 0 is never a limit)
  // A mimic joint (the scripts' `follows j times A plus B`) is no part of the pose: its
  // value is q = times * q_follows + plus, in scene units (times converts the leader's
  // unit to this joint's).  follows = 0: an independent joint, one value of the pose.
  // A mimic joint's leader is an earlier independent joint; its initial value is the
  // one its leader's gives, and it has no limit of its own.
  int follows = 0;
  double times = 1.0;
  double plus = 0.0;             // rad or mm
};

// Body 0 is the system's base; body k (k >= 1) is moved by joint k.
struct Body {
  int index = 0;
  std::string name;              // "ABB_IRB1600_12#3"
  std::vector<Mesh> meshes;      // already in the body frame (composite transforms applied)
  // The same geometry as exact shapes for the contact queries (primitives as boxes,
  // cylinders, ...; parts as their triangle meshes), in the body frame.
  std::vector<geometry::CollisionShape> collision;
  Eigen::Vector3f color{0.8f, 0.8f, 0.8f};  // clamped to 0..1
  bool rendered = false;         // a Render statement names this body; only rendered
                                 // bodies are drawn (as in the paper's BondSimVisual)
};

struct Probe {
  std::string name;              // "Point1"
  int body = 0;                  // body the point is fixed in
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // point frame in that body
  int refer = 0;                 // body whose frame the coordinates are reported in
};

// Where a Part statement's mesh came from; informational (`bondsim-visual check`).
struct PartFile {
  std::string name;              // as in the script: "Base"
  std::string path;              // the file found on the part search path
  double scale = 1.0;            // the script's `scale` (file units -> mm)
  std::size_t triangles = 0;
};

// A Contact statement: the pair of bodies whose contact points are queried.  A side
// named by a set uses only that set's shapes of the body it was added to.
struct ContactPair {
  std::string name;              // the statement's name: "Tip"
  int body_a = 0;                // scene body indices (0 = the system base)
  int body_b = 0;
  double margin = 0;             // mm; report contact points when distance < margin
  std::vector<std::size_t> shapes_a;  // indices into bodies[body_a].collision
  std::vector<std::size_t> shapes_b;  // indices into bodies[body_b].collision
};

struct Scene {
  std::string system_name;       // "ABB_IRB1600_12"
  std::string source_file;       // the script it came from
  Eigen::Isometry3d system = Eigen::Isometry3d::Identity();  // model frame in viewer frame
  std::vector<Joint> joints;     // joints[k-1] is joint k; each parent before its children
  std::vector<Body> bodies;      // bodies[k] is body k; size == joints.size() + 1
  std::vector<Probe> probes;
  std::vector<ContactPair> contacts;  // one per Contact statement, in script order
  // Added by the script front end (visual-core); the renderer may ignore both.
  std::vector<PartFile> parts;   // one per Part statement, in script order
  std::vector<std::string> warnings;  // "FILE:LINE:COL: warning: ..." found while building
};

}  // namespace bondsim::visual
