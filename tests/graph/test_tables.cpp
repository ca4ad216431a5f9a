// table(FILE, X, Y, x [, METHOD]) in models: values from a CSV file beside the model,
// linear and cubic, of time or of an unknown, the derivative der() takes through a cubic
// table, and every problem with the data reported at its place (FILE:LINE:COL).
#include <gtest/gtest.h>

#include <string>

#include "bondsim/graph/load_model.h"
#include "diagnostics/source_error.h"
#include "tests/graph/system_eval.h"
#include "tests/visual/temp_dir.h"

namespace {

using bondsim::SourceError;
using bondsim::graph::load_model;
using bondsim::testing::output_at;
using bondsim::testing::Point;
using bondsim::testing::TempDir;

const char* kCsv =
    "# joint positions\n"
    "t_s, q_rad, z_m\n"
    "0, 0, 1\n"
    "1, 1, 3\n"
    "\n"
    "2, 0, -1\n";

bondsim::graph::LoadedModel load(const TempDir& dir, const std::string& body) {
  return load_model(dir.write("m.bgm", "model m {\n" + body + "}\n"), {});
}

std::string error_of(const TempDir& dir, const std::string& body) {
  try {
    load(dir, body);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Tables, LinearAndCubicOfTime) {
  TempDir dir;
  dir.write("data/joints.csv", kCsv);
  const auto lm = load(dir,
                       "  output lin = table(\"data/joints.csv\", \"t_s\", \"z_m\", t);\n"
                       "  output cub = table(\"data/joints.csv\", 1, 2, t, \"cubic\");\n"
                       "  output dcub = der(table(\"data/joints.csv\", \"t_s\", \"q_rad\", t, \"cubic\"));\n");
  Point p;
  auto at = [&](const char* c, double t) {
    p.t = t;
    return output_at(lm.system, c, p);
  };
  // Exactly the tabulated values at the nodes.
  EXPECT_EQ(at("lin", 0), 1.0);
  EXPECT_EQ(at("lin", 1), 3.0);
  EXPECT_EQ(at("lin", 2), -1.0);
  EXPECT_EQ(at("cub", 1), 1.0);
  EXPECT_EQ(at("cub", 2), 0.0);
  // Between them by hand: linear 1 + 2 * 0.5; the natural spline through (0,0), (1,1),
  // (2,0) is 1.5 t - 0.5 t^3 on [0, 1], with derivative 1.5 - 1.5 t^2.
  EXPECT_DOUBLE_EQ(at("lin", 0.5), 2.0);
  EXPECT_DOUBLE_EQ(at("lin", 1.25), 2.0);
  EXPECT_NEAR(at("cub", 0.5), 0.6875, 1e-15);
  EXPECT_NEAR(at("dcub", 0.5), 1.125, 1e-15);
  EXPECT_NEAR(at("dcub", 1.5), -1.125, 1e-15);
}

TEST(Tables, OfAnUnknownAndSharedBetweenCalls) {
  TempDir dir;
  dir.write("road.csv", kCsv);
  const auto lm = load(dir,
                       "  variable x;\n"
                       "  equation x = 0;\n"
                       "  signal road = table(\"road.csv\", \"t_s\", \"z_m\", x);\n"
                       "  output z = road;\n"
                       "  output z2 = table(\"road.csv\", \"t_s\", \"z_m\", x) - road;\n");
  Point p;
  p.y["x"] = 0.75;
  EXPECT_DOUBLE_EQ(output_at(lm.system, "z", p), 2.5);
  // The same table at the same abscissa is one node: the difference folds to 0.
  EXPECT_EQ(output_at(lm.system, "z2", p), 0.0);
  EXPECT_EQ(lm.system.pool.tables().size(), 1u);
}

TEST(Tables, ConstantAbscissaGivesAParameter) {
  TempDir dir;
  dir.write("road.csv", kCsv);
  const auto lm = load(dir, "  parameter z0 = table(\"road.csv\", \"t_s\", \"z_m\", 1.5);\n  output z = z0;\n");
  EXPECT_DOUBLE_EQ(output_at(lm.system, "z", Point{}), 1.0);
}

TEST(Tables, ErrorsNameTheirPlace) {
  TempDir dir;
  dir.write("road.csv", kCsv);
  const std::string m = (dir.path() / "m.bgm").string();
  const std::string csv = (dir.path() / "road.csv").string();
  EXPECT_NE(error_of(dir, "  output z = table(\"none.csv\", 1, 2, t);\n")
                .find(m + ":2:20: error: found no readable file " + (dir.path() / "none.csv").string()),
            std::string::npos)
      << error_of(dir, "  output z = table(\"none.csv\", 1, 2, t);\n");
  EXPECT_NE(error_of(dir, "  output z = table(\"road.csv\", \"t_s\", \"zz\", t);\n")
                .find(m + ":2:39: error: found no column 'zz' in " + csv + ", expected one of: t_s, q_rad, z_m"),
            std::string::npos);
  EXPECT_NE(error_of(dir, "  output z = table(\"road.csv\", 1, 4, t);\n")
                .find(m + ":2:35: error: found column 4 as the y column of table(), expected a column name or a "
                          "number from 1 to 3"),
            std::string::npos);
  EXPECT_NE(error_of(dir, "  output z = table(\"road.csv\", 1, 2, t, \"spline\");\n")
                .find(m + ":2:41: error: found \"spline\" as the method of table(), expected \"linear\" or \"cubic\""),
            std::string::npos);

  dir.write("bad.csv", "t, y\n0, 1\n1, 2x\n");
  const std::string bad = (dir.path() / "bad.csv").string();
  const std::string e1 = error_of(dir, "  output z = table(\"bad.csv\", 1, 2, t);\n");
  EXPECT_NE(e1.find(bad + ":3:4: error: found '2x' in column 2, expected a finite number"), std::string::npos) << e1;
  EXPECT_NE(e1.find("note: the model reads it at " + m + ":2:20"), std::string::npos) << e1;

  dir.write("short.csv", "t, y\n0, 1\n1\n");
  EXPECT_NE(error_of(dir, "  output z = table(\"short.csv\", 1, 2, t);\n")
                .find((dir.path() / "short.csv").string() + ":3:1: error: found 1 fields, expected 2 like the header"),
            std::string::npos);

  dir.write("back.csv", "t, y\n0, 1\n1, 2\n1, 3\n");
  const std::string e2 = error_of(dir, "  output z = table(\"back.csv\", \"t\", \"y\", t);\n");
  EXPECT_NE(e2.find((dir.path() / "back.csv").string() +
                    ":4:1: error: found x = 1 after 1 in the x column of a table, expected strictly increasing values"),
            std::string::npos)
      << e2;
  // Decreasing abscissae are just as wrong; the y column may decrease.
  dir.write("rev.csv", "t, y\n0, 3\n1, 2\n");
  EXPECT_NE(error_of(dir, "  output z = table(\"rev.csv\", \"y\", \"t\", t);\n").find("rev.csv:3:4: error: found x = 2 after 3"),
            std::string::npos);
  EXPECT_EQ(error_of(dir, "  output z = table(\"rev.csv\", \"t\", \"y\", t);\n"), "no error");
}

}  // namespace
