// The `bondsim` program (bondsim/cli/): run with the model's defaults and with
// overrides, --stats, model path resolution, and the error messages of bad input.
#include <gtest/gtest.h>

#include "bondsim/plot/csv_table.h"
#include "tests/engine/plot_pixels.h"
#include "tests/engine/process.h"

using namespace bondsim::test;

namespace {
const std::string kExe = BONDSIM_EXE;
std::string model(const std::string& name) { return std::string(BONDSIM_ENGINE_MODELS) + "/" + name; }
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST(Cli, RunWritesTheOutputGridWithOverrides) {
  const auto csv = scratch_dir() / "run_overrides.csv";
  const Finished f = run({kExe, "run", model("msd_free.bgm"), "--t-end", "0.5", "--output-interval",
                          "0.1", "--out", csv.string()},
                         "run_overrides");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto rows = lines(slurp(csv));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0], "t_s,x_m,v_mps,F_spring_N");
  // The first row is the initial state, exactly: x0 = 0.1, v0 = 0.5, k x0 = 5.
  EXPECT_EQ(rows[1], "0,0.1,0.5,5");
  EXPECT_EQ(rows[6].rfind("0.5,", 0), 0u) << rows[6];
}

TEST(Cli, SetOverridesAParameterAndStatsArePrinted) {
  const auto csv = scratch_dir() / "run_set.csv";
  // The path without .bgm resolves to the model file.
  const std::string path = model("msd_free");
  const Finished f = run({kExe, "run", path, "--t-end", "0.1", "--set", "k=80", "--stats", "--out",
                          csv.string()},
                         "run_set");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto rows = lines(slurp(csv));
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[1], "0,0.1,0.5,8");  // k x0 with k = 80
  for (const char* key : {"steps: ", "residual evaluations: ", "Jacobian evaluations: ",
                          "nonlinear iterations: ", "error test failures: ", "events: "})
    EXPECT_NE(f.out.find(key), std::string::npos) << key << " missing in\n" << f.out;
}

TEST(Cli, CheckListsStatesAlgebraicUnknownsAndParameters) {
  const Finished f = run({kExe, "check", model("flow_driven_inertia.bgm")}, "check");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  // With a constant inertia the state is the flow: only the source is differentiated.
  for (const char* key : {"states:\n  mass.f", "algebraic unknowns:\n", "parameters:\n", "  w = 3\n",
                          "equations:\n", "constraints (enforced at initialisation",
                          "index reduction: 1 equations differentiated"})
    EXPECT_NE(f.out.find(key), std::string::npos) << key << " missing in\n" << f.out;
}

TEST(Cli, BadArgumentsAreClearErrors) {
  const auto csv = (scratch_dir() / "bad.csv").string();
  const Finished set = run({kExe, "run", model("msd_free.bgm"), "--set", "k", "--out", csv}, "bad_set");
  EXPECT_EQ(set.exit_code, 1);
  EXPECT_NE(set.err.find("--set: 'k', expected path=number"), std::string::npos) << set.err;
  const Finished tol = run({kExe, "run", model("msd_free.bgm"), "--rtol", "-1", "--out", csv}, "bad_tol");
  EXPECT_EQ(tol.exit_code, 1);
  EXPECT_NE(tol.err.find("rtol: "), std::string::npos) << tol.err;
  EXPECT_NE(tol.err.find("expected a positive number"), std::string::npos) << tol.err;
  const Finished none = run({kExe, "run", model("no_such_model"), "--out", csv}, "bad_model");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no_such_model"), std::string::npos) << none.err;
  const Finished no_out = run({kExe, "run", model("msd_free.bgm")}, "no_out");
  EXPECT_NE(no_out.exit_code, 0);
  EXPECT_NE(no_out.err.find("--out"), std::string::npos) << no_out.err;
  const Finished dir = run({kExe, "run", model("msd_free.bgm"), "--out", "/nonexistent/dir/x.csv"}, "bad_out");
  EXPECT_EQ(dir.exit_code, 1);
  EXPECT_NE(dir.err.find("cannot create /nonexistent/dir/x.csv"), std::string::npos) << dir.err;
}

TEST(Cli, StructurallySingularModelNamesItsEquations) {
  const std::string file = model("singular_two_flow_sources.bgm");
  for (const char* cmd : {"check", "run"}) {
    std::vector<std::string> args = {kExe, cmd, file};
    if (std::string(cmd) == "run") {
      args.push_back("--t-end");
      args.push_back("1");
      args.push_back("--out");
      args.push_back((scratch_dir() / "singular.csv").string());
    }
    const Finished f = run(args, std::string("singular_") + cmd);
    EXPECT_EQ(f.exit_code, 1) << cmd;
    // The first line: the location of the first equation of the over-determined part.
    EXPECT_EQ(f.err.rfind(file + ":4:3: error: structurally singular system", 0), 0u) << f.err;
    EXPECT_NE(f.err.find(file + ":4:3: equation of a (Sf)"), std::string::npos) << f.err;
    EXPECT_NE(f.err.find(file + ":5:3: equation of b (Sf)"), std::string::npos) << f.err;
    EXPECT_NE(f.err.find("not determined by any equation"), std::string::npos) << f.err;
    EXPECT_NE(f.err.find("expected one equation for each unknown"), std::string::npos) << f.err;
  }
}

TEST(Cli, PlotDrawsColumnsOfARunAndNamesMissingOnes) {
  const auto csv = scratch_dir() / "plot_run.csv";
  const auto png = scratch_dir() / "plot_run.png";
  ASSERT_EQ(run({kExe, "run", model("bouncing_mass.bgm"), "--out", csv.string()}, "plot_run").exit_code, 0);
  const Finished f = run({kExe, "plot", csv.string(), "x_m", "v_mps", "--out", png.string()}, "plot_png");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  // x_m and v_mps have different units: two panels, 1200 x 450 pixels each by default.
  const Image im = read_png_file(png);
  ASSERT_EQ(im.width, 1200);
  ASSERT_EQ(im.height, 900);
  const bondsim::plot::CsvTable t = bondsim::plot::read_csv(csv);
  for (int p = 0; p < 2; ++p) {
    const PlotFrame frame = find_frame(im, 450 * p, 450 * (p + 1));
    ASSERT_TRUE(frame.found()) << "panel " << p;
    const auto& y = t.columns[static_cast<std::size_t>(1 + p)];
    const CurveCheck c = check_curve(im, frame, window_of(t.columns[0], y), t.columns[0], y, kFirstCurve);
    // Measured: 1820 and 2024 curve pixels, every sample within 1.00 and 1.11 pixels of
    // one, every curve pixel within 0.95 and 0.88 pixels of the polyline through the
    // 1501 rows.  Bounds: about half the pixels, 3 pixels (~3x), as in test_plot.cpp.
    EXPECT_GT(c.pixels, 1000u) << "panel " << p;
    EXPECT_LE(c.farthest_sample, 3.0) << "panel " << p;
    EXPECT_LE(c.farthest_pixel, 3.0) << "panel " << p;
  }
  const Finished bad = run({kExe, "plot", csv.string(), "y_m", "--out", png.string()}, "plot_bad");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("no column 'y_m', expected one of: t_s, x_m, v_mps, F_ground_N"), std::string::npos)
      << bad.err;
}
