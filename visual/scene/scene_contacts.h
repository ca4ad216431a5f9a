#pragma once
// The contact queries of a scene's Contact pairs (scene.contacts), on FCL: built once
// from a constant Scene (exact shapes, BVH meshes), then queried at any pose; the pose is
// passed in, nothing is cached between queries, and query() is const and safe to call
// from several threads at once.
//
// Points come in the script's root frame (the system frame, body 0; what probes report
// by default) and its units (mm).  See geometry/collision/pair_query.h for what one
// query returns, and docs/contact.md.

#include <cstddef>
#include <vector>

#include "geometry/collision/contact_point.h"
#include "geometry/collision/fcl_shape.h"
#include "visual/scene/kinematics.h"
#include "visual/scene/scene.h"

namespace bondsim::visual {

class SceneContacts {
 public:
  // Throws std::invalid_argument when a pair names a body or shape the scene does not
  // have, a side with no shapes, or geometry FCL cannot hold (the script front end
  // reports these, located, before a Scene exists; this guards hand-built scenes).
  // `scene` must outlive this object (the queries read its joints).
  explicit SceneContacts(const Scene& scene);

  // Contact points of pair `index` (scene.contacts[index]) at `pose`: up to 4 when
  // penetrating or within the margin (a manifold), else exactly one (distance > 0, the
  // nearest points).  Throws std::out_of_range for a bad index, std::invalid_argument
  // for a pose of the wrong size.
  std::vector<geometry::ContactPoint> query(std::size_t index, const Pose& pose) const;

  std::size_t size() const { return pairs_.size(); }

 private:
  struct Pair {
    int body_a = 0;
    int body_b = 0;
    double margin = 0;
    std::vector<geometry::FclShape> shapes_a;
    std::vector<geometry::FclShape> shapes_b;
  };
  const Scene* scene_;
  std::vector<Pair> pairs_;
};

}  // namespace bondsim::visual
