// The multibody builtins (bondsim/multibody/builtins.h): mesh_volume, mesh_com and
// mesh_inertia of a part file, found by the model's part search, against the closed
// forms of a box; and their errors.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bondsim/dae/diagnostic.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/multibody/builtins.h"
#include "geometry/meshfile/write_stl.h"

namespace fs = std::filesystem;
using bondsim::graph::BuiltinArg;
using bondsim::graph::BuiltinContext;
using bondsim::graph::ConstMatrix;

namespace {

// Box [x0, x0+a] x [y0, y0+b] x [z0, z0+c] (mm), outward winding.
bondsim::geometry::TriangleSoup box(double x0, double y0, double z0, double a, double b, double c) {
  bondsim::geometry::TriangleSoup s;
  s.source = "box";
  s.positions = {{x0, y0, z0},         {x0 + a, y0, z0},         {x0 + a, y0 + b, z0},
                 {x0, y0 + b, z0},     {x0, y0, z0 + c},         {x0 + a, y0, z0 + c},
                 {x0 + a, y0 + b, z0 + c}, {x0, y0 + b, z0 + c}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return s;
}

class MultibodyBuiltins : public ::testing::Test {
 protected:
  void SetUp() override {
    bondsim::multibody::register_multibody_builtins(bondsim::graph::builtin_registry());
    dir_ = fs::temp_directory_path() /
           ("bondsim_mb_builtins_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "parts");
    // 100 x 200 x 300 mm, its corner at (1000, -50, 20) mm: far from the origin, like
    // the robot's parts drawn in world coordinates.
    bondsim::geometry::write_binary_stl(dir_ / "parts" / "Box.stl", box(1000, -50, 20, 100, 200, 300), "Box");
    ctx_.model_file = dir_ / "model.bgm";
    ctx_.where = {ctx_.model_file.string(), 3, 7};
  }
  void TearDown() override { fs::remove_all(dir_); }

  static BuiltinArg text(const std::string& s) { return BuiltinArg{true, s, {}}; }
  static BuiltinArg number(double v) { return BuiltinArg{false, {}, ConstMatrix::scalar(v)}; }
  ConstMatrix call(const std::string& name, const std::vector<BuiltinArg>& args) {
    const auto* b = bondsim::graph::builtin_registry().find(name);
    EXPECT_NE(b, nullptr) << name;
    return b->fn(args, ctx_);
  }

  fs::path dir_;
  BuiltinContext ctx_;
};

}  // namespace

TEST_F(MultibodyBuiltins, BoxVolumeCentreAndInertia) {
  // The STL stores single-precision corners: 1000.0, 1100.0, ... are exact in float, so
  // the closed forms hold to double rounding (relative 1e-12 is generous).
  const ConstMatrix v = call("mesh_volume", {text("Box")});
  ASSERT_EQ(v.values.size(), 1u);
  EXPECT_NEAR(v.values[0], 0.1 * 0.2 * 0.3, 1e-12 * 0.006);

  const ConstMatrix c = call("mesh_com", {text("Box")});
  ASSERT_EQ(c.rows, 3);
  ASSERT_EQ(c.cols, 1);
  EXPECT_NEAR(c.values[0], 1.05, 1e-12);
  EXPECT_NEAR(c.values[1], 0.05, 1e-12);
  EXPECT_NEAR(c.values[2], 0.17, 1e-12);

  const double m = 12.0;
  const ConstMatrix J = call("mesh_inertia", {text("Box"), number(m)});
  ASSERT_EQ(J.rows, 3);
  ASSERT_EQ(J.cols, 3);
  const double a = 0.1, b = 0.2, h = 0.3;
  const double expected[9] = {m * (b * b + h * h) / 12, 0, 0, 0, m * (a * a + h * h) / 12, 0,
                              0, 0, m * (a * a + b * b) / 12};
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(J.values[static_cast<std::size_t>(k)], expected[k], 1e-12) << k;
}

TEST_F(MultibodyBuiltins, MeshUnitArgumentScalesLengths) {
  // The same file read as if in metres: lengths x1000, volume x1e9, inertia x1e6.
  const double v_mm = call("mesh_volume", {text("Box")}).values[0];
  const double v_m = call("mesh_volume", {text("Box"), number(1.0)}).values[0];
  EXPECT_NEAR(v_m / v_mm, 1e9, 1e-3);
  const double j_mm = call("mesh_inertia", {text("Box"), number(1.0)}).values[0];
  const double j_m = call("mesh_inertia", {text("Box"), number(1.0), number(1.0)}).values[0];
  EXPECT_NEAR(j_m / j_mm, 1e6, 1e-6);
}

TEST_F(MultibodyBuiltins, MissingPartListsTheFoldersSearched) {
  try {
    call("mesh_volume", {text("NoSuchPart")});
    FAIL() << "expected a ModelError";
  } catch (const bondsim::dae::ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("model.bgm:3:7: error: found no mesh file for part \"NoSuchPart\""),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("note: searched " + fs::weakly_canonical(dir_ / "parts").string()), std::string::npos)
        << what;
  }
}

TEST_F(MultibodyBuiltins, OpenMeshIsAModelErrorNamingTheFile) {
  auto open = box(0, 0, 0, 1, 1, 1);
  open.triangles.pop_back();
  bondsim::geometry::write_binary_stl(dir_ / "parts" / "Open.stl", open, "Open");
  try {
    call("mesh_com", {text("Open")});
    FAIL() << "expected a ModelError";
  } catch (const bondsim::dae::ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("model.bgm:3:7: error: found part \"Open\" unusable in mesh_com"), std::string::npos)
        << what;
    EXPECT_NE(what.find("Open.stl"), std::string::npos) << what;
  }
}

TEST_F(MultibodyBuiltins, BadArgumentsAreModelErrors) {
  EXPECT_THROW(call("mesh_volume", {number(3.0)}), bondsim::dae::ModelError);
  EXPECT_THROW(call("mesh_inertia", {text("Box"), number(-1.0)}), bondsim::dae::ModelError);
  EXPECT_THROW(call("mesh_com", {text("Box"), number(0.0)}), bondsim::dae::ModelError);
}

TEST_F(MultibodyBuiltins, PartsFolderFromEnvironment) {
  const fs::path elsewhere = dir_ / "elsewhere";
  fs::create_directories(elsewhere);
  bondsim::geometry::write_binary_stl(elsewhere / "Cube.stl", box(0, 0, 0, 10, 10, 10), "Cube");
  ::setenv("BONDSIM_PARTS", (dir_ / "nothing:" ).string().append(elsewhere.string()).c_str(), 1);
  const double v = call("mesh_volume", {text("Cube")}).values[0];
  ::unsetenv("BONDSIM_PARTS");
  EXPECT_NEAR(v, 1e-6, 1e-18);
}

TEST_F(MultibodyBuiltins, UsableInAModelsParameters) {
  // Through the language: the builtin runs at elaboration, its value is a constant in
  // the model's equations (here the flow of a linear R driven by an effort source).
  const std::string text =
      "model UsesParts {\n"
      "  parameter V = mesh_volume(\"Box\");\n"
      "  Se s(e = 1000 * V);\n"
      "  R r(R = 2);\n"
      "  bond s -> r;\n"
      "  output f = r.f;\n"
      "}\n";
  const auto loaded = bondsim::graph::load_model_text(text, ctx_.model_file, {});
  bool found = false;
  for (const auto& line : loaded.system.parameters)
    if (line.rfind("V = ", 0) == 0) {
      found = true;
      EXPECT_NEAR(std::stod(line.substr(4)), 0.006, 1e-12) << line;
    }
  EXPECT_TRUE(found);
}

TEST_F(MultibodyBuiltins, ModelErrorPointsAtTheCall) {
  const std::string text =
      "model Bad {\n"
      "  parameter V = mesh_volume(\"Nope\");\n"
      "  Se s(e = V);\n"
      "  R r(R = 2);\n"
      "  bond s -> r;\n"
      "}\n";
  try {
    bondsim::graph::load_model_text(text, ctx_.model_file, {});
    FAIL() << "expected a ModelError";
  } catch (const bondsim::dae::ModelError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 17);
    EXPECT_NE(std::string(e.what()).find("no mesh file for part \"Nope\""), std::string::npos) << e.what();
  }
}
