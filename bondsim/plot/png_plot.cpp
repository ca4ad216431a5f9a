#include "bondsim/plot/png_plot.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "bondsim/plot/panel_layout.h"

namespace bondsim::plot {

namespace {

// Distinct colours for up to eight curves per panel (then they repeat).
constexpr int kPalette[8][3] = {{31, 119, 180}, {214, 39, 40},  {44, 160, 44},  {255, 127, 14},
                                {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}};

// Draws y(x) as polylines broken at non-finite values.
void draw_curve(plstream& pls, const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> px, py;
  auto flush = [&] {
    if (px.size() >= 2) pls.line(static_cast<PLINT>(px.size()), px.data(), py.data());
    px.clear();
    py.clear();
  };
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      px.push_back(x[i]);
      py.push_back(y[i]);
    } else {
      flush();
    }
  }
  flush();
}

}  // namespace

void write_png(const PlotSpec& spec, const std::filesystem::path& out, PngSize size) {
  {  // PLplot exits the process on fatal driver errors: check the file first.
    std::ofstream probe(out, std::ios::binary | std::ios::trunc);
    if (!probe) throw std::runtime_error("cannot write " + out.string());
  }
  if (spec.panels.empty()) throw std::runtime_error("nothing to plot, expected at least one column");
  const auto& x = *spec.x;
  AxisRange xr;
  for (double v : x) xr.add(v);
  if (!(xr.lo < xr.hi)) xr.pad();

  auto pls = std::make_unique<plstream>();
  pls->sdev("pngcairo");
  pls->sfnam(out.c_str());
  const int height = size.panel_height * static_cast<int>(spec.panels.size());
  pls->setopt("geometry", (std::to_string(size.width) + "x" + std::to_string(height)).c_str());
  pls->scolbg(255, 255, 255);
  pls->scol0(1, 0, 0, 0);
  pls->scol0(15, 200, 200, 200);
  for (int i = 0; i < 8; ++i) pls->scol0(2 + i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  pls->init();
  pls->ssub(1, static_cast<PLINT>(spec.panels.size()));
  pls->schr(0.0, 1.1);
  const std::vector<AxisRange> ranges = panel_ranges(spec);
  const PanelMargins margins = panel_margins(spec, ranges);
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const Panel& panel = spec.panels[p];
    const AxisRange& yr = ranges[p];
    const bool first = p == 0, last = p + 1 == spec.panels.size();
    pls->adv(0);
    // The margins are in character heights; the viewport is in the subpage's normalised
    // coordinates.
    PLFLT def_ht = 0, ht = 0, sx0 = 0, sx1 = 0, sy0 = 0, sy1 = 0;
    pls->gchr(def_ht, ht);
    pls->gspa(sx0, sx1, sy0, sy1);
    const double sub_w = (sx1 - sx0) / ht, sub_h = (sy1 - sy0) / ht;
    const double left = margins.left / sub_w, right = 1.0 - margins.right / sub_w;
    const bool scaled = scaled_axis(yr);
    pls->vpor(left, right, margins.bottom(last) / sub_h, 1.0 - margins.top(first, scaled) / sub_h);
    pls->wind(xr.lo, xr.hi, yr.lo, yr.hi);
    pls->width(1.0);
    pls->col0(15);  // light grid under the curves, then the black frame and labels
    pls->box("g", 0.0, 0, "g", 0.0, 0);
    pls->col0(1);
    pls->box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    if (last) pls->mtex("b", 3.2, 0.5, 0.5, spec.x_label.c_str());
    pls->mtex("l", margins.y_label_disp, 0.5, 0.5, panel.y_label.c_str());
    if (first) pls->mtex("t", margins.title_disp(scaled), 0.5, 0.5, spec.title.c_str());
    std::vector<PLINT> opts, colours, styles;
    std::vector<PLFLT> widths;
    std::vector<const char*> names;
    const std::vector<double> line_widths = curve_widths(panel, yr);
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const PLINT colour = 2 + static_cast<PLINT>(i % 8);
      const PLFLT w = line_widths[i];
      pls->col0(colour);
      pls->width(w);
      draw_curve(*pls, x, *panel.series[i].y);
      opts.push_back(PL_LEGEND_LINE);
      colours.push_back(colour);
      styles.push_back(1);
      widths.push_back(w);
      names.push_back(panel.series[i].name.c_str());
    }
    if (panel.series.size() > 1) {
      const auto n = static_cast<PLINT>(names.size());
      std::vector<PLINT> text_colours(names.size(), 1);
      const double vp_w = (right - left) * sub_w;  // the legend's offsets are in viewport widths
      PLFLT lw = 0, lh = 0;
      pls->col0(1);
      pls->width(1.0);
      pls->legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                  PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, margins.legend_gap / vp_w, 0.0,
                  margins.legend_sample / vp_w, 0, 1, 1, 0, 0, n, opts.data(), 0.8, 0.9, 2.0, 0.0,
                  text_colours.data(), names.data(), nullptr, nullptr, nullptr, nullptr, colours.data(),
                  styles.data(), widths.data(), nullptr, nullptr, nullptr, nullptr);
    }
  }
  pls.reset();  // plend1: the driver writes the PNG here
  std::error_code ec;
  if (std::filesystem::file_size(out, ec) == 0 || ec)
    throw std::runtime_error("PLplot wrote no image to " + out.string());
}

}  // namespace bondsim::plot
