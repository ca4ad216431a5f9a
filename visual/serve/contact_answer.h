#pragma once
// The contact pairs' part of a PROBE: the scene's contact points (geometry/, from
// SceneContacts) as the protocol's plain values (ipc/, which knows nothing of geometry).

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/collision/contact_point.h"
#include "ipc/protocol/messages.h"
#include "visual/scene/kinematics.h"
#include "visual/scene/scene_contacts.h"

namespace bondsim::visual {

ipc::ContactPoint to_wire(const geometry::ContactPoint& c);

// For each pair index (into scene.contacts), in the order given, its points at `pose`,
// into `out` (one entry per index, storage reused).  Throws std::runtime_error if a query
// returns no point or more than a PROBE carries: the server sends that to the client as
// ERROR rather than a frame the client would refuse.
void answer_contacts(const SceneContacts& contacts, std::span<const std::size_t> pairs, const Pose& pose,
                     std::vector<ipc::PairContacts>& out);

}  // namespace bondsim::visual
