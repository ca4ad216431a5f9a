// `bondsim info MODEL --json` through the real executable: the IRB 1600's seven bodies
// with the robot's 250 kg spread by volume, centres of mass in their joints' frames and
// inertias, checked against the part meshes measured here directly (meshfile reader +
// mass properties, without the model, the language or the builtins); and its errors.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "geometry/mass/mesh_mass_properties.h"
#include "tests/engine/process.h"
#include "geometry/meshfile/read_mesh.h"

namespace {

const char* const kParts[7] = {
    "IRB1600_X-120_m2004_rev0_01-1_Body0", "IRB1600_X-120_m2004_rev0_01-7_Body1",
    "IRB1600_X-120_m2004_rev0_01-4_Body2", "IRB1600_X-120_m2004_rev0_01-5_Body3",
    "IRB1600_X-120_m2004_rev0_01-3_Body4", "IRB1600_X-120_m2004_rev0_01-2_Body5",
    "IRB1600_X-120_m2004_rev0_01-6_Body6"};
// Each body's joint origin at the zero pose (Table 4), m; the base's frame is the origin.
const std::array<Eigen::Vector3d, 7> kJointAt = {Eigen::Vector3d(0, 0, 0),        Eigen::Vector3d(0, 0, 0),
                                                 Eigen::Vector3d(0.150, 0, 0.4865), Eigen::Vector3d(0.150, 0, 0.9615),
                                                 Eigen::Vector3d(0.750, 0, 0.9615), Eigen::Vector3d(0.750, 0, 0.9615),
                                                 Eigen::Vector3d(0.750, 0, 0.9615)};

bondsim::test::Finished info(const std::string& model, const std::string& tag) {
  return bondsim::test::run({BONDSIM_EXE, "info", std::string(BONDSIM_SOURCE_DIR) + "/" + model, "--json"}, tag);
}

}  // namespace

TEST(InfoCli, Irb1600BodiesFromThePartMeshes) {
  const auto r = info("models/abb_irb1600", "info_irb");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("model"), "abb_irb1600");
  const auto& bodies = j.at("rigid_bodies");
  ASSERT_EQ(bodies.size(), 7u);

  // The meshes measured directly, at unit density in mm.
  std::array<bondsim::geometry::MassProperties, 7> props;
  double volume = 0.0;
  for (int i = 0; i < 7; ++i) {
    props[static_cast<std::size_t>(i)] = bondsim::geometry::mass_properties(
        bondsim::geometry::read_mesh(std::string(BONDSIM_SOURCE_DIR) + "/models/parts/" + kParts[i] + ".stl"), 1.0);
    volume += props[static_cast<std::size_t>(i)].volume;
  }
  double total = 0.0;
  for (int i = 0; i < 7; ++i) {
    const auto& b = bodies.at(static_cast<std::size_t>(i));
    const auto& p = props[static_cast<std::size_t>(i)];
    EXPECT_EQ(b.at("joint").get<int>(), i);
    EXPECT_EQ(b.at("name").get<std::string>(), i == 0 ? "base" : "link" + std::to_string(i));
    const double m = b.at("mass_kg").get<double>();
    total += m;
    // Mass in proportion to volume (the paper's rule); the JSON carries shortest
    // round-trip doubles, so only the arithmetic's rounding separates them.
    EXPECT_NEAR(m, 250.0 * p.volume / volume, 1e-12 * 250.0) << kParts[i];
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(b.at("com_m").at(static_cast<std::size_t>(a)).get<double>(),
                  p.com[a] * 1e-3 - kJointAt[static_cast<std::size_t>(i)][a], 1e-12)
          << kParts[i] << " axis " << a;
      EXPECT_NEAR(b.at("gravity_mps2").at(static_cast<std::size_t>(a)).get<double>(), a == 2 ? -9.81 : 0.0, 0.0);
    }
    // Inertia about the centre of mass of the solid with mass m: kg mm^2 -> kg m^2.
    const Eigen::Matrix3d J = bondsim::geometry::with_mass(p, m).inertia_com * 1e-6;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(b.at("inertia_kgm2").at(static_cast<std::size_t>(a)).at(static_cast<std::size_t>(c)).get<double>(),
                    J(a, c), 1e-12 * J.norm())
            << kParts[i] << " (" << a << "," << c << ")";
  }
  EXPECT_NEAR(total, 250.0, 1e-10);
}

TEST(InfoCli, PendulumHasOneBodyAndTextOutput) {
  const auto r = info("models/impact_pendulum", "info_pendulum");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("rigid_bodies").size(), 1u);
  const auto& rod = j.at("rigid_bodies").at(0);
  EXPECT_EQ(rod.at("name"), "rod");
  EXPECT_EQ(rod.at("joint"), 1);
  EXPECT_DOUBLE_EQ(rod.at("mass_kg").get<double>(), 1.0);
  // J about the COM of a solid cylinder across its axis: m (L^2/12 + D^2/16).
  EXPECT_NEAR(rod.at("inertia_kgm2").at(0).at(0).get<double>(), 1.0 / 12 + 0.02184 * 0.02184 / 16, 1e-15);
  const auto text = bondsim::test::run({BONDSIM_EXE, "info", std::string(BONDSIM_SOURCE_DIR) + "/models/impact_pendulum"},
                                       "info_text");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("rod"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("1 rigid body"), std::string::npos) << text.out;
}

TEST(InfoCli, MissingModelIsAnErrorNotACrash) {
  const auto r = info("models/no_such_model", "info_missing");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.err.find("no_such_model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
}
