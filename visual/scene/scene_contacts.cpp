#include "visual/scene/scene_contacts.h"

#include <stdexcept>
#include <string>

#include "geometry/collision/pair_query.h"

namespace bondsim::visual {

namespace {

std::vector<geometry::FclShape> side_shapes(const Scene& scene, const ContactPair& pair, int body,
                                            const std::vector<std::size_t>& indices) {
  if (body < 0 || static_cast<std::size_t>(body) >= scene.bodies.size())
    throw std::invalid_argument("contact '" + pair.name + "': body " + std::to_string(body) +
                                ", expected 0 .. " + std::to_string(scene.bodies.size() - 1));
  const auto& collision = scene.bodies[static_cast<std::size_t>(body)].collision;
  if (indices.empty())
    throw std::invalid_argument("contact '" + pair.name + "': body '" +
                                scene.bodies[static_cast<std::size_t>(body)].name +
                                "' with no shapes, expected a body with geometry");
  std::vector<geometry::FclShape> out;
  for (std::size_t i : indices) {
    if (i >= collision.size())
      throw std::invalid_argument("contact '" + pair.name + "': shape " + std::to_string(i) +
                                  " of a body with " + std::to_string(collision.size()));
    out.push_back(geometry::make_fcl_shape(collision[i]));
  }
  return out;
}

}  // namespace

SceneContacts::SceneContacts(const Scene& scene) : scene_(&scene) {
  for (const auto& c : scene.contacts) {
    Pair p;
    p.body_a = c.body_a;
    p.body_b = c.body_b;
    p.margin = c.margin;
    p.shapes_a = side_shapes(scene, c, c.body_a, c.shapes_a);
    p.shapes_b = side_shapes(scene, c, c.body_b, c.shapes_b);
    pairs_.push_back(std::move(p));
  }
}

std::vector<geometry::ContactPoint> SceneContacts::query(std::size_t index, const Pose& pose) const {
  if (index >= pairs_.size())
    throw std::out_of_range("SceneContacts::query: pair " + std::to_string(index) + " of " +
                            std::to_string(pairs_.size()));
  const Pair& p = pairs_[index];
  const auto frames = body_frames(*scene_, pose);
  return geometry::query_contacts(p.shapes_a, frames[static_cast<std::size_t>(p.body_a)],
                                  p.shapes_b, frames[static_cast<std::size_t>(p.body_b)], p.margin);
}

}  // namespace bondsim::visual
