// Plots (bondsim/plot/): CSV reading with located errors, unit-aware labels, panel
// grouping, and a PNG from PLplot with the requested size whose pixels show the data.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "bondsim/plot/axis_label.h"
#include "bondsim/plot/csv_table.h"
#include "bondsim/plot/plot_spec.h"
#include "bondsim/plot/png_plot.h"
#include "tests/engine/plot_pixels.h"
#include "tests/engine/process.h"

using namespace bondsim::plot;
using namespace bondsim::test;

namespace {
std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto p = scratch_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}
// Big-endian 32-bit integer at offset i of a PNG file.
std::uint32_t be32(const std::string& s, std::size_t i) {
  return (std::uint32_t(std::uint8_t(s[i])) << 24) | (std::uint32_t(std::uint8_t(s[i + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[i + 2])) << 8) | std::uint32_t(std::uint8_t(s[i + 3]));
}
}  // namespace

TEST(Plot, LabelsCarryTheUnitOfTheColumnName) {
  EXPECT_EQ(label_of("tip_x_mm").text(), "tip_x [mm]");
  EXPECT_EQ(label_of("tau1_Nm").text(), "tau1 [N m]");
  EXPECT_EQ(label_of("v_mps").text(), "v [m/s]");
  EXPECT_EQ(label_of("t_s").text(), "t [s]");
  EXPECT_EQ(label_of("q1_rad").unit, "rad");
  EXPECT_EQ(label_of("count").text(), "count");          // no unit part
  EXPECT_EQ(label_of("mode_xyz").text(), "mode_xyz");    // not a known unit
}

TEST(Plot, CsvReaderDropsAnIncompleteLastRowAndLocatesBadCells) {
  const CsvTable t = read_csv(write_file("ok.csv", "t_s,x_m\n0,1\n0.5,2\n1,3"));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_TRUE(t.dropped_incomplete_row);
  EXPECT_EQ(t.columns[1][1], 2.0);
  try {
    read_csv(write_file("bad.csv", "t_s,x_m\n0,1\n0.5,abc\n"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3:5: error: 'abc' in column x_m, expected a number"),
              std::string::npos)
        << e.what();
  }
  try {
    read_csv(write_file("short.csv", "t_s,x_m\n0\n"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short.csv:2:1: error: 1 values, expected 2"), std::string::npos)
        << e.what();
  }
}

TEST(Plot, ColumnsSharingAUnitShareAPanel) {
  const CsvTable t = read_csv(write_file("three.csv", "t_s,x_mm,y_mm,tau_Nm\n0,1,2,3\n1,2,3,4\n"));
  const PlotSpec joint = make_plot_spec(t, {"x_mm", "y_mm", "tau_Nm"}, false, "t");
  ASSERT_EQ(joint.panels.size(), 2u);
  EXPECT_EQ(joint.panels[0].series.size(), 2u);
  EXPECT_EQ(joint.panels[0].y_label, "[mm]");
  EXPECT_EQ(joint.panels[1].y_label, "tau [N m]");
  EXPECT_EQ(joint.x_label, "t [s]");
  EXPECT_EQ(make_plot_spec(t, {"x_mm", "y_mm"}, true, "t").panels.size(), 2u);
  try {
    make_plot_spec(t, {"z_mm"}, false, "t");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'z_mm', expected one of: t_s, x_mm, y_mm, tau_Nm"),
              std::string::npos)
        << e.what();
  }
}

TEST(Plot, WritesAPngOfTheRequestedSizeThatShowsTheData) {
  std::string csv = "t_s,x_m,v_mps\n";
  for (int i = 0; i <= 100; ++i)
    csv += std::to_string(i * 0.01) + "," + std::to_string(std::sin(i * 0.1)) + "," +
           std::to_string(std::cos(i * 0.1)) + "\n";
  const CsvTable t = read_csv(write_file("curve.csv", csv));
  const auto png = scratch_dir() / "curve.png";
  write_png(make_plot_spec(t, {"x_m", "v_mps"}, false, "curves"), png, {640, 300});
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(bytes, 16), 640u);
  EXPECT_EQ(be32(bytes, 20), 600u);  // two panels (m and m/s) of 300 pixels

  const Image im = read_png_file(png);
  ASSERT_EQ(im.width, 640);
  ASSERT_EQ(im.height, 600);
  // Measured: 93% of the pixels are white background, the rest frame, grid, text and
  // curves; a plot without its curves is 94% white, so the curves are checked below.
  const double white = white_fraction(im);
  EXPECT_GT(white, 0.8);
  EXPECT_LT(white, 0.99);
  for (int p = 0; p < 2; ++p) {
    const PlotFrame f = find_frame(im, 300 * p, 300 * (p + 1));
    ASSERT_TRUE(f.found()) << "panel " << p;
    // The frame sits inside its panel with room for the labels (measured: columns
    // 77..591, rows 48..251 and 348..551).
    EXPECT_GT(f.left, 20) << "panel " << p;
    EXPECT_LT(f.right, 630) << "panel " << p;
    EXPECT_GT(f.bottom - f.top, 150) << "panel " << p;
    const auto& y = t.columns[static_cast<std::size_t>(1 + p)];
    const CurveCheck c = check_curve(im, f, window_of(t.columns[0], y), t.columns[0], y, kFirstCurve);
    // Measured: 1094 and 1054 curve pixels; every sample within 0.70 and 1.05 pixels of
    // one, every curve pixel within 0.98 pixels of the polyline (a 2-pixel antialiased
    // line, a frame found to a pixel).  Bounds: half the pixels, 3 pixels (~3x).  With
    // no curves drawn the sample distance is infinite; with y upside down it is 118 px.
    EXPECT_GT(c.pixels, 500u) << "panel " << p;
    EXPECT_LE(c.farthest_sample, 3.0) << "panel " << p;
    EXPECT_LE(c.farthest_pixel, 3.0) << "panel " << p;
  }
}
