// Annotations: structured facts a component declares for tools (bondsim info), one per
// instance, with number, string and matrix fields evaluated from its parameters.
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"

namespace {

using bondsim::dae::Annotation;
using bondsim::graph::load_model_text;

TEST(Annotations, OnePerInstanceWithTheirFields) {
  const auto lm = load_model_text(R"(
component Link {
  parameter m = 1;
  parameter c = [0, 0, 0];
  parameter J = eye(3);
  parameter n = 0;
  port p;
  R r (1);
  bond p -> r;
  annotate rigid_body (mass_kg = m, com_m = c, inertia_kgm2 = J, joint = n, part = "Body" );
}
model robot {
  Se s (e = 1);
  0 j;
  Link link1 (m = 2.5, c = [0.1, 0, 0.2], n = 1);
  Link link2 (m = 4, J = diag(1, 2, 3), n = 2);
  bond s -> j;
  bond j -> link1;
  bond j -> link2;
  annotate model_info (gravity_mps2 = [0, 0, -9.81]);
}
)", "robot.bgm", {});
  const auto& an = lm.system.annotations;
  ASSERT_EQ(an.size(), 3u);
  EXPECT_EQ(an[0].kind, "model_info");
  EXPECT_EQ(an[0].path, "");
  EXPECT_EQ(an[1].kind, "rigid_body");
  EXPECT_EQ(an[1].path, "link1");
  EXPECT_EQ(std::get<double>(an[1].fields.at("mass_kg")), 2.5);
  EXPECT_EQ(std::get<double>(an[1].fields.at("joint")), 1);
  EXPECT_EQ(std::get<std::string>(an[1].fields.at("part")), "Body");
  const auto& com = std::get<Annotation::Matrix>(an[1].fields.at("com_m"));
  EXPECT_EQ(com.rows, 3);
  EXPECT_EQ(com.cols, 1);
  EXPECT_EQ(com.values, (std::vector<double>{0.1, 0, 0.2}));
  EXPECT_EQ(an[2].path, "link2");
  const auto& J = std::get<Annotation::Matrix>(an[2].fields.at("inertia_kgm2"));
  EXPECT_EQ(J.rows, 3);
  EXPECT_EQ(J.cols, 3);
  EXPECT_EQ(J.values, (std::vector<double>{1, 0, 0, 0, 2, 0, 0, 0, 3}));
  EXPECT_EQ(an[2].where.line, 10);
  EXPECT_EQ(an[2].where.column, 3);
}

TEST(Annotations, FieldsMustBeConstant) {
  try {
    load_model_text("model m {\n  annotate x (speed = 2 * t);\n}", "a.bgm", {});
    FAIL();
  } catch (const bondsim::SourceError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("a.bgm:2:27: error: found the time t in annotation field speed, expected a constant", 0), 0u)
        << e.what();
  }
  try {
    load_model_text("model m {\n  annotate x (a = 1, a = 2);\n}", "a.bgm", {});
    FAIL();
  } catch (const bondsim::SourceError& e) {
    EXPECT_EQ(e.where().column, 22) << e.what();
  }
}

}  // namespace
