// Plot layout (bondsim/plot/plot_spec.h, panel_layout.h): COLUMN arguments into panels,
// the panels' shared y labels, the tick label width estimate, which curves are drawn
// wide beneath a coinciding one, and in the PNG itself: the legend right of the data
// area (none of its pixels inside), both of two coinciding curves visible.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <fstream>

#include "bondsim/plot/panel_layout.h"
#include "bondsim/plot/plot_spec.h"
#include "bondsim/plot/png_plot.h"
#include "tests/engine/process.h"

using namespace bondsim::plot;
using bondsim::test::scratch_dir;

namespace {

using Groups = std::vector<std::vector<std::string>>;

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto p = scratch_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string error_of(const std::vector<std::string>& args, bool stacked) {
  try {
    panel_groups(args, stacked);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

struct Rgb {
  int width = 0, height = 0;
  std::vector<unsigned char> px;
  const unsigned char* at(int x, int y) const {
    return &px[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x))];
  }
};

Rgb read_rgb(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str())) throw std::runtime_error("cannot read " + file.string());
  image.format = PNG_FORMAT_RGB;
  Rgb out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.px.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.px.data(), 0, nullptr)) throw std::runtime_error("cannot decode");
  return out;
}

// The palette's first two colours (png_plot.cpp), to a few levels of anti-aliasing.
bool near(const unsigned char* p, int r, int g, int b) {
  return std::abs(p[0] - r) <= 20 && std::abs(p[1] - g) <= 20 && std::abs(p[2] - b) <= 20;
}
bool blue(const unsigned char* p) { return near(p, 31, 119, 180); }
bool red(const unsigned char* p) { return near(p, 214, 39, 40); }
// The frame: black, one pixel wide, so a line between pixel columns is mid-grey.
bool dark(const unsigned char* p) { return p[0] < 140 && p[1] < 140 && p[2] < 140; }

}  // namespace

TEST(PlotLayout, CommaGroupsMakeOnePanelPerArgument) {
  EXPECT_EQ(panel_groups({"tip_x_mm,Point1_x_mm", "tip_y_mm,Point1_y_mm", "q1_rad"}, false),
            (Groups{{"tip_x_mm", "Point1_x_mm"}, {"tip_y_mm", "Point1_y_mm"}, {"q1_rad"}}));
  // Without commas: one panel per unit, in the order the units first appear; --stacked:
  // one per column.
  EXPECT_EQ(panel_groups({"x_mm", "tau_Nm", "y_mm"}, false), (Groups{{"x_mm", "y_mm"}, {"tau_Nm"}}));
  EXPECT_EQ(panel_groups({"x_mm", "y_mm"}, true), (Groups{{"x_mm"}, {"y_mm"}}));
  EXPECT_EQ(error_of({"a_mm,,b_mm"}, false), "found an empty column name in 'a_mm,,b_mm', expected COLUMN[,COLUMN...]");
  EXPECT_EQ(error_of({"a_mm,"}, false), "found an empty column name in 'a_mm,', expected COLUMN[,COLUMN...]");
  EXPECT_EQ(error_of({"a_mm,b_mm"}, true),
            "found --stacked with column groups (COLUMN,COLUMN), expected one or the other");
}

TEST(PlotLayout, APanelIsLabelledWithWhatItsColumnsShare) {
  EXPECT_EQ(shared_label({"tip_x_mm"}), "tip_x [mm]");
  EXPECT_EQ(shared_label({"tip_x_mm", "Point1_x_mm"}), "x [mm]");        // last words
  EXPECT_EQ(shared_label({"dev_x_m", "dev_y_m", "dev_z_m"}), "dev [m]");  // first words
  EXPECT_EQ(shared_label({"x_mm", "y_mm"}), "[mm]");
  EXPECT_EQ(shared_label({"tau1_Nm", "tau2_Nm"}), "[N m]");
  EXPECT_EQ(shared_label({"x_m", "v_mps"}), "value");
  EXPECT_EQ(shared_label({"a_x_m", "b_x_mps"}), "x");  // no common unit
}

TEST(PlotLayout, TickLabelWidthFollowsDigitsSignAndDecimals) {
  EXPECT_EQ(tick_label_chars(-650, 900), 4);     // "-500"
  EXPECT_EQ(tick_label_chars(90, 1460), 4);      // "1400"
  EXPECT_EQ(tick_label_chars(-0.05, 1.05), 3);   // "0.8": step 0.2
  EXPECT_EQ(tick_label_chars(-3.3, 3.3), 2);     // "-2": step 1
  EXPECT_EQ(tick_label_chars(-1e-8, 1.8e-7), 4); // scaled (x10^-7): "1.5"
  EXPECT_TRUE(scaled_axis({-1e-8, 1.8e-7}));
  EXPECT_FALSE(scaled_axis({-650, 900}));
}

TEST(PlotLayout, OnlyACurveThatALaterOneCoincidesWithIsDrawnWide) {
  const std::vector<double> a{0, 1, 2, 3}, a_close{0.01, 1.01, 2.0, 3.0}, b{3, 2, 1, 0};
  AxisRange r;
  for (double v : a) r.add(v);
  r.pad();  // 0.01 of the padded range 3.3 is 0.033
  Panel panel{"", {{"a", &a}, {"a_close", &a_close}, {"b", &b}}};
  EXPECT_EQ(curve_widths(panel, r), (std::vector<double>{6.0, 2.0, 2.0}));
  Panel apart{"", {{"a", &a}, {"b", &b}}};
  EXPECT_EQ(curve_widths(apart, r), (std::vector<double>{2.0, 2.0}));
}

// A panel of two coinciding flat curves at y = 0: a legend in the top right of the data
// area would put its red sample inside the frame, above the curve, and a red curve drawn
// as wide as the blue one would hide it.
TEST(PlotLayout, LegendLiesRightOfTheDataAndCoincidingCurvesBothShow) {
  std::string csv = "t_s,tip_x_mm,Point1_x_mm\n";
  for (int i = 0; i <= 100; ++i)
    csv += std::to_string(i * 0.01) + ",0,0\n";
  const CsvTable t = read_csv(write_file("layout.csv", csv));
  const auto png = scratch_dir() / "layout.png";
  write_png(make_plot_spec(t, Groups{{"tip_x_mm", "Point1_x_mm"}}, "layout"), png, {800, 400});
  const Rgb img = read_rgb(png);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 400);
  // The frame's right edge: the rightmost column that is dark over most of the height.
  int frame_right = -1;
  for (int x = img.width - 1; x >= 0 && frame_right < 0; --x) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) n += dark(img.at(x, y)) ? 1 : 0;
    if (n > img.height / 2) frame_right = x;
  }
  ASSERT_GT(frame_right, img.width / 2);
  // Red inside the frame only on the curve's row, within its width; some red (the
  // legend's sample) right of the frame.
  int curve_lo = img.height, curve_hi = -1, red_outside = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (!red(img.at(x, y))) continue;
      if (x < frame_right) {
        curve_lo = std::min(curve_lo, y);
        curve_hi = std::max(curve_hi, y);
      } else {
        ++red_outside;
      }
    }
  ASSERT_GE(curve_hi, 0) << "no red curve";
  EXPECT_LE(curve_hi - curve_lo, 4) << "red inside the data area off the curve's row: rows " << curve_lo << ".."
                                    << curve_hi;
  EXPECT_GT(red_outside, 20) << "no legend sample right of the data area";
  // Blue (the wide curve beneath) just above and below the red one, mid-plot.
  int blue_above = 0, blue_below = 0;
  for (int x = frame_right / 3; x < frame_right / 3 + 50; ++x)
    for (int d = 1; d <= 4; ++d) {
      blue_above += blue(img.at(x, curve_lo - d)) ? 1 : 0;
      blue_below += blue(img.at(x, curve_hi + d)) ? 1 : 0;
    }
  EXPECT_GT(blue_above, 40);
  EXPECT_GT(blue_below, 40);
}
