#include "visual/view/view_frame.h"

namespace bondsim::visual {

ViewFrame make_view_frame(const Scene& scene, const SceneContacts* contacts, const Pose& pose) {
  ViewFrame f;
  f.pose = pose;
  const std::vector<Eigen::Isometry3d> model = body_frames(scene, pose);
  f.bodies.reserve(model.size());
  for (const Eigen::Isometry3d& m : model) f.bodies.push_back(scene.system * m);
  f.probes.reserve(scene.probes.size());
  for (const Probe& p : scene.probes)
    f.probes.push_back(f.bodies[static_cast<std::size_t>(p.body)] * p.local.translation());
  if (contacts) {
    for (std::size_t i = 0; i < contacts->size(); ++i) {
      // Only points in contact or within the margin: apart, the nearest points' normal
      // says where the bodies are closest, not a contact.
      for (const geometry::ContactPoint& c : contacts->query(i, pose)) {
        if (!(c.distance < scene.contacts[i].margin) && !(c.distance < 0.0)) continue;
        f.contacts.push_back({i, scene.system * c.on_a, scene.system.linear() * c.normal, c.distance});
      }
    }
  }
  return f;
}

}  // namespace bondsim::visual
