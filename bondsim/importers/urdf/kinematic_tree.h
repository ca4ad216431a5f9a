#pragma once
// The robot as the simulation sees it: rigid bodies joined by movable joints.  Links
// joined by fixed joints are merged into one body (masses, centres of mass and
// inertias added in the body frame); a body's frame is the URDF frame of its first
// link (the one its movable joint moves, or the root link).
//
// Checks, each a SourceError at the element: a joint naming a link that does not exist;
// a link that is the child of two joints ("reached twice"); a kinematic loop (links
// that no path from the root reaches: every one of them has a parent, so they close a
// cycle); more than one root; an inertia that is not symmetric positive definite for a
// link with mass; a body moved by a joint whose links have no mass at all (massless
// links are merged through fixed joints, and rejected where a joint would move them);
// a floating joint anywhere but as the root link's only joint (a free base); a mimic joint whose leader is
// missing, not movable, or itself a mimic.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bondsim/importers/urdf/urdf_document.h"

namespace bondsim::importers::urdf {

// A link inside a body, at `in_body` (its frame in the body frame).
struct MergedLink {
  std::size_t link = 0;  // index into Document::links
  Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();
};

struct Body {
  std::string name;  // the first link's name
  std::vector<MergedLink> links;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about com, body axes, kg m^2
  std::optional<std::size_t> joint;                       // the movable joint that moves it (none: the root)
  std::vector<std::size_t> child_joints;                  // movable joints it carries, in file order
};

struct MovableJoint {
  std::size_t urdf = 0;  // index into Document::joints
  std::string name;
  JointType type = JointType::revolute;  // revolute, continuous, prismatic or floating
  std::size_t parent = 0;                // body indices
  std::size_t child = 0;
  // The child body's frame in the parent body's frame at q = 0 (fixed links between
  // them included), and the unit axis in the child's (= the joint's) frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  std::optional<Limit> limit;
  double damping = 0.0;
  double friction = 0.0;
  // Mimic: q = multiplier * q_leader + offset (leader: index into Tree::joints).
  std::optional<std::size_t> leader;
  double multiplier = 1.0;
  double offset = 0.0;
  int index = 0;  // 1..n for the independent joints (URDF order), 0 for a mimic or the floating joint
};

struct Tree {
  Document document;
  std::vector<Body> bodies;           // parents before children; bodies[0] is the root
  std::vector<MovableJoint> joints;   // in URDF order
  bool floating_base = false;         // the root's only movable joint is a floating joint
  std::vector<std::size_t> independent() const;  // joints with index > 0, by index
  std::vector<std::size_t> leaf_links() const;    // links with no child link, file order
  // The body that holds a link and the link's frame in that body.
  const MergedLink& placement(std::size_t link, std::size_t* body) const;
};

Tree build_tree(Document document);

}  // namespace bondsim::importers::urdf
