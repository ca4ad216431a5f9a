// The visualizer's answer with contacts (visual/serve/scene_service.h, contact_answer.h):
// the offer lists the script's contact pairs, a STATE's reply carries the requested
// pairs' points as SceneContacts computes them, converted field for field, and the
// distance is the closed form of the pendulum's end disc against the ground.

#include <gtest/gtest.h>

#include <cmath>

#include "visual/scene/scene_contacts.h"
#include "visual/script/load_script.h"
#include "visual/serve/contact_answer.h"
#include "visual/serve/scene_service.h"

namespace bv = bondsim::visual;
namespace ipc = bondsim::ipc;

namespace {

bv::Scene pendulum() {
  return bv::load_scene(std::string(BONDSIM_SOURCE_DIR) + "/scripts/impact_pendulum_v1_contact.scn");
}

}  // namespace

TEST(CosimSceneServiceContacts, OfferListsTheScriptsPairs) {
  const bv::Scene scene = pendulum();
  bv::SceneService service(scene, {});
  EXPECT_EQ(service.offer("").contacts, std::vector<std::string>{"Tip"});
  EXPECT_EQ(service.offer("").probes, std::vector<std::string>{"Point1"});
}

TEST(CosimSceneServiceContacts, ReplyCarriesTheQueriedPointsFieldForField) {
  const bv::Scene scene = pendulum();
  bv::SceneService service(scene, {});
  const bv::SceneContacts queries(scene);
  const std::size_t tip[] = {0};
  for (int k = 0; k <= 40; ++k) {
    const double phi = -0.12 - 0.00125 * k;  // from 43 mm apart to 6 mm deep
    const ipc::ProbeReply r = service.answer(ipc::State{static_cast<std::uint64_t>(k + 1), 0.001 * k, {phi}}, tip);
    bv::Pose pose(1);
    pose[0] = phi;
    const auto expected = queries.query(0, pose);
    ASSERT_EQ(r.contacts.size(), 1u);
    ASSERT_EQ(r.contacts[0].size(), expected.size()) << "phi " << phi;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const ipc::ContactPoint& got = r.contacts[0][i];
      EXPECT_EQ(got.distance, expected[i].distance);
      EXPECT_EQ(got.on_a, (ipc::Point3{expected[i].on_a.x(), expected[i].on_a.y(), expected[i].on_a.z()}));
      EXPECT_EQ(got.on_b, (ipc::Point3{expected[i].on_b.x(), expected[i].on_b.y(), expected[i].on_b.z()}));
      EXPECT_EQ(got.normal, (ipc::Point3{expected[i].normal.x(), expected[i].normal.y(), expected[i].normal.z()}));
    }
    // Independently: the rod's end disc (radius 10.84 mm, centre the probe Point1 at the
    // tip) against the face x = 173.648 mm.  The bound is the contact queries' own.
    const double closed = 173.648 - (r.points[0].x + 10.84 * std::cos(phi));
    EXPECT_NEAR(r.contacts[0][0].distance, closed, 1e-6) << "phi " << phi;
  }
}

TEST(CosimSceneServiceContacts, NoPairsAskedForGivesAVersionOneReply) {
  const bv::Scene scene = pendulum();
  bv::SceneService service(scene, {});
  const ipc::ProbeReply r = service.answer(ipc::State{1, 0.0, {-0.15}});
  EXPECT_TRUE(r.contacts.empty());
  EXPECT_EQ(r.points.size(), 1u);
}
