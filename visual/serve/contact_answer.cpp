#include "visual/serve/contact_answer.h"

#include <stdexcept>
#include <string>

namespace bondsim::visual {

namespace {

ipc::Point3 to_wire(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

ipc::ContactPoint to_wire(const geometry::ContactPoint& c) {
  return {c.distance, to_wire(c.on_a), to_wire(c.on_b), to_wire(c.normal)};
}

void answer_contacts(const SceneContacts& contacts, std::span<const std::size_t> pairs, const Pose& pose,
                     std::vector<ipc::PairContacts>& out) {
  out.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::vector<geometry::ContactPoint> points = contacts.query(pairs[i], pose);
    if (points.empty() || points.size() > ipc::kMaxContactPoints) {
      throw std::runtime_error("contact pair " + std::to_string(pairs[i] + 1) + " gave " +
                               std::to_string(points.size()) + " points, expected 1 to " +
                               std::to_string(ipc::kMaxContactPoints));
    }
    ipc::PairContacts& pair = out[i];
    pair.clear();
    for (const geometry::ContactPoint& c : points) pair.push_back(to_wire(c));
  }
}

}  // namespace bondsim::visual
