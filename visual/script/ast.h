#pragma once
// The syntax tree of a scene script: what was written, with where it was written, and
// nothing resolved yet (names are strings, transforms are lists of steps).  The
// parser (parser.h) checks what one statement can check on its own: token order,
// number forms and ranges, joint numbering; build_scene.h resolves names and bodies.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "diagnostics/source_error.h"
#include "visual/scene/scene.h"

namespace bondsim::visual::ast {

// One step of a transform, in the order written: "shift x 1 z 2" or "euler a b c".
struct TransformStep {
  enum class Kind { Shift, Euler };
  Kind kind = Kind::Shift;
  Eigen::Vector3d values = Eigen::Vector3d::Zero();  // mm for Shift, degrees for Euler (ZYZ)
  SourceLoc loc;
};

// "( step step ... )"; no steps (absent or "()") is the identity.
struct Transform {
  std::vector<TransformStep> steps;
  SourceLoc loc;  // of '(' when written
};

// A name as used in Set/Render/Probe: "Base", or a body "Impact_Pendulum#1".
struct NameRef {
  std::string text;               // as written: "Impact_Pendulum#1"
  std::string name;               // before '#': "Impact_Pendulum"
  std::optional<int> body_index;  // after '#': 1
  SourceLoc loc;
};

struct Number {
  double value = 0.0;
  SourceLoc loc;
};

struct JointDecl {
  int index = 0;
  SourceLoc loc;  // of the Joint keyword
  Transform offset;
  JointType type = JointType::Revolute;
  int axis = 2;  // 0 = x, 1 = y, 2 = z
  int parent = 0;      // the body it hangs on: "on m", else index - 1
  SourceLoc parent_loc;  // of m when written
  // "follows j [times A] [plus B]": q_k = A q_j + B in script units (deg or mm); 0: none.
  int follows = 0;
  double times = 1.0;
  double plus = 0.0;
  SourceLoc follows_loc, times_loc, plus_loc;  // of j, A and B when written
};

// "Project NAME (T) Joint ... initial (...) maximum (...) ;"  (or Robot).
struct SystemDecl {
  std::string keyword;  // "Project" or "Robot", as written
  std::string name;
  SourceLoc loc;
  SourceLoc name_loc;
  Transform transform;
  std::vector<JointDecl> joints;
  std::vector<Number> initial;  // script units (degrees / mm); empty: all zero
  std::vector<Number> maximum;  // script units; empty: no limits
};

struct Cube {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};
struct Cylinder {
  double diameter = 0.0;
  double length = 0.0;
  int resolution = 16;
};
struct Sphere {
  double diameter = 0.0;
  int resolution = 16;
};
struct Cone {
  double diameter = 0.0;  // at z = 0
  double top = 0.0;       // diameter at z = length; 0 is a pointed cone
  double length = 0.0;
  int resolution = 16;
};
struct Prism {
  double length = 0.0;
  std::vector<Eigen::Vector2d> polygon;  // in the xy plane, either orientation
};
struct Module {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;  // 0-based vertex indices, counter-clockwise outside
};

struct ShapeDecl {
  std::string keyword;  // "cube", as written
  std::string name;
  SourceLoc loc;
  SourceLoc name_loc;
  std::variant<Cube, Cylinder, Sphere, Cone, Prism, Module> shape;
};

struct PartDecl {
  std::string name;
  double scale = 1.0;
  SourceLoc loc;
  SourceLoc name_loc;
};

struct SetItem {
  NameRef ref;
  Transform transform;
};

struct SetDecl {
  NameRef target;
  std::vector<SetItem> items;
  SourceLoc loc;
};

struct RenderDecl {
  NameRef body;
  std::optional<Eigen::Vector3d> color;  // as written, not yet clamped
  SourceLoc loc;
};

struct ProbeDecl {
  std::string name;
  SourceLoc name_loc;
  NameRef body;
  Transform local;
  std::optional<NameRef> refer;  // absent: the system frame (body 0)
  SourceLoc loc;
};

// "Contact NAME BODY_A BODY_B [margin M] ;": each side a body SYSTEM or SYSTEM#k, or a
// set added to one.
struct ContactDecl {
  std::string name;
  SourceLoc name_loc;
  NameRef body_a;
  NameRef body_b;
  double margin = 0.0;  // mm
  SourceLoc loc;
};

using Statement = std::variant<ShapeDecl, PartDecl, SetDecl, RenderDecl, ProbeDecl, ContactDecl>;

struct Script {
  std::string file;
  SystemDecl system;
  std::vector<Statement> statements;  // in source order, the system statement excluded
};

}  // namespace bondsim::visual::ast
