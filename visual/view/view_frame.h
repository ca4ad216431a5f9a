#pragma once
// What the browser viewer draws at one pose, computed from the constant Scene by its
// kinematics (the page never repeats them): each body's frame in the viewer frame (what
// the renderer draws with), each probe point in the viewer frame (its markers), and the
// contact points of the scene's Contact pairs (arrows along their normals).

#include <Eigen/Geometry>
#include <vector>

#include "geometry/collision/contact_point.h"
#include "visual/scene/kinematics.h"
#include "visual/scene/scene.h"
#include "visual/scene/scene_contacts.h"

namespace bondsim::visual {

struct ViewContact {
  std::size_t pair = 0;        // index into scene.contacts
  Eigen::Vector3d point;       // on body A, viewer frame, mm
  Eigen::Vector3d normal;      // unit, viewer frame, from A towards B
  double distance = 0;         // mm, < 0 when penetrating
};

struct ViewFrame {
  Pose pose;                                  // the joint values (rad, mm)
  std::vector<Eigen::Isometry3d> bodies;      // one per scene body, viewer frame
  std::vector<Eigen::Vector3d> probes;        // one per scene probe, viewer frame, mm
  std::vector<ViewContact> contacts;          // points within their pair's margin
};

// `contacts` may be null (no arrows); the pose must have one value per joint
// (std::invalid_argument otherwise, from the kinematics).
ViewFrame make_view_frame(const Scene& scene, const SceneContacts* contacts, const Pose& pose);

}  // namespace bondsim::visual
