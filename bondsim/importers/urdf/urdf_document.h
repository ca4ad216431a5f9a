#pragma once
// A URDF file as it is written: the robot's links and joints with every value the
// importer uses, each element with its place in the file (for messages).  Read with
// tinyxml2, which gives the line of every element and of a malformed document; the
// column is the one of the element's '<' on that line.  Nothing is interpreted here
// (no tree, no merging): see kinematic_tree.h.
//
// Kept from the URDF specification: <robot name>; <material name><color rgba/></material>
// at robot level (referenced by name from a visual) or inline; <link name> with
// <inertial> (<origin xyz rpy/>, <mass value/>, <inertia ixx ixy ixz iyy iyz izz/>),
// <visual> and <collision> (<origin/>, <geometry> holding one of <mesh filename scale/>,
// <box size/>, <cylinder radius length/>, <sphere radius/>; a visual's <material>);
// <joint name type> with <origin/>, <parent link/>, <child link/>, <axis xyz/> (default
// 1 0 0), <limit lower upper effort velocity/>, <dynamics damping friction/>,
// <mimic joint multiplier offset/>.  Other elements (<transmission>, <gazebo>, ...) are
// ignored.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "diagnostics/source_error.h"

namespace bondsim::importers::urdf {

struct Inertial {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // COM frame in the link frame
  double mass = 0.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, COM-frame axes
  SourceLoc where;
};

struct Geometry {
  enum class Kind { mesh, box, cylinder, sphere };
  Kind kind = Kind::box;
  std::string filename;  // mesh: the URI as written
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box
  double radius = 0.0;                              // cylinder, sphere
  double length = 0.0;                              // cylinder
  SourceLoc where;
};

struct Shape {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Geometry geometry;
  std::optional<Eigen::Vector4d> rgba;  // visuals: the material's colour, if it has one
  SourceLoc where;
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
  SourceLoc where;
};

enum class JointType { revolute, continuous, prismatic, fixed, floating };

std::string joint_type_name(JointType type);

struct Limit {
  double lower = 0.0;
  double upper = 0.0;
  double effort = 0.0;
  double velocity = 0.0;
};

struct Mimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
  SourceLoc where;
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  std::string parent;
  std::string child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in the parent's
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();            // joint (child) frame, as written
  std::optional<Limit> limit;
  double damping = 0.0;
  double friction = 0.0;
  std::optional<Mimic> mimic;
  SourceLoc where;
};

struct Document {
  std::filesystem::path file;
  std::string robot_name;
  std::vector<Link> links;    // in file order
  std::vector<Joint> joints;  // in file order
  SourceLoc where;            // the <robot> element
};

// Throws SourceError at the offending element: a malformed XML document (its line), a
// missing required element or attribute, a value that is not a number, a negative
// mass, a duplicate link or joint name, an unknown joint type or a type the importer
// does not take (planar).
Document read_document(const std::filesystem::path& file);

// The same from text (tests); `file` names it in messages and resolves nothing.
Document read_document_text(const std::string& text, const std::filesystem::path& file);

}  // namespace bondsim::importers::urdf
