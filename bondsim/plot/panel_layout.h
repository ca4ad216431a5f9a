#pragma once
// Where the parts of a stacked plot go, in PLplot's unit for text, the character height:
// each panel's data area, with the y tick labels and the y label left of it and the
// legend right of it, outside the data.  Every panel gets the same left and right
// margins, so the time axes line up.

#include <cstddef>
#include <limits>
#include <vector>

#include "bondsim/plot/plot_spec.h"

namespace bondsim::plot {

// The range of the finite values of a panel's curves.
struct AxisRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v);
  // A 5 % margin; a flat or empty range gets a visible height.
  void pad();
};

// The padded y range of each panel.
std::vector<AxisRange> panel_ranges(const PlotSpec& spec);

// The characters of the widest tick label PLplot writes on an axis over [lo, hi]: the
// integer digits, the sign of a negative tick, and the decimals its tick step needs (about six ticks, steps
// 1, 2 or 5 times a power of ten); PLplot switches to a scaled label (x10^k) beyond 1e6
// and below 1e-4, whose tick labels are at most four characters.
int tick_label_chars(double lo, double hi);

// Whether PLplot writes this axis's tick labels scaled, with a "(x10^k)" label above
// the axis's top end (the range beyond 1e6 or below 1e-4).
bool scaled_axis(const AxisRange& range);

// The line width of each curve of a panel: 2, and 6 for a curve that a later one
// coincides with (never more than 1 % of the axis range apart, a few pixels), so the
// narrow later curve drawn on top leaves both visible (Fig. 11: the dynamics' tip and
// the visualizer's Point1).
std::vector<double> curve_widths(const Panel& panel, const AxisRange& range);

struct PanelMargins {
  double left = 0;           // y tick labels and the y label
  double right = 0;          // the legend (or a little room)
  double y_label_disp = 0;   // from the data area's left edge to the y label
  double legend_gap = 0;     // from the data area's right edge to the legend
  double legend_sample = 0;  // the length of a legend's line sample
  // The title above the first panel; a scaled axis's "(x10^k)" above the axis, below
  // the title.
  double top(bool first, bool scaled) const { return (first ? 3.2 : 1.4) + (scaled ? 1.6 : 0.0); }
  double title_disp(bool scaled) const { return scaled ? 3.6 : 2.0; }
  double bottom(bool last) const { return last ? 4.2 : 2.8; }  // x label on the last
};

// The average width of a character of the pngcairo device's sans-serif font, in
// character heights: 0.79 for digits and 0.9 for curve names, measured in its PNGs.
constexpr double kDigitWidth = 0.8;
constexpr double kNameCharWidth = 1.0;

PanelMargins panel_margins(const PlotSpec& spec, const std::vector<AxisRange>& ranges);

}  // namespace bondsim::plot
