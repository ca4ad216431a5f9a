#include "bondsim/plot/panel_layout.h"

#include <algorithm>
#include <cmath>

namespace bondsim::plot {

void AxisRange::add(double v) {
  if (std::isfinite(v)) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

void AxisRange::pad() {
  if (!(lo <= hi)) lo = -1, hi = 1;
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double d = std::max(1.0, std::fabs(hi)) * 0.1;
    lo -= d;
    hi += d;
  } else {
    const double d = 0.05 * (hi - lo);
    lo -= d;
    hi += d;
  }
}

std::vector<AxisRange> panel_ranges(const PlotSpec& spec) {
  std::vector<AxisRange> out;
  for (const Panel& panel : spec.panels) {
    AxisRange r;
    for (const Series& s : panel.series)
      for (double v : *s.y) r.add(v);
    r.pad();
    out.push_back(r);
  }
  return out;
}

bool scaled_axis(const AxisRange& range) {
  const double mag = std::max(std::fabs(range.lo), std::fabs(range.hi));
  return std::isfinite(mag) && mag > 0 && (mag >= 1e6 || mag < 1e-4);
}

std::vector<double> curve_widths(const Panel& panel, const AxisRange& range) {
  std::vector<double> widths(panel.series.size(), 2.0);
  const double close = 0.01 * (range.hi - range.lo);
  for (std::size_t later = 1; later < panel.series.size(); ++later)
    for (std::size_t earlier = 0; earlier < later; ++earlier) {
      const auto& a = *panel.series[earlier].y;
      const auto& b = *panel.series[later].y;
      bool coincide = a.size() == b.size();
      for (std::size_t i = 0; coincide && i < a.size(); ++i)
        if (std::isfinite(a[i]) && std::isfinite(b[i])) coincide = std::fabs(a[i] - b[i]) <= close;
      if (coincide) widths[earlier] = 6.0;
    }
  return widths;
}

int tick_label_chars(double lo, double hi) {
  const double mag = std::max(std::fabs(lo), std::fabs(hi));
  if (!(mag > 0) || !std::isfinite(mag) || scaled_axis({lo, hi})) return 4;
  const double raw = (hi - lo) / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / decade < 1.5 ? decade : raw / decade < 3.5 ? 2 * decade : 5 * decade;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  const int digits = std::max(1, static_cast<int>(std::floor(std::log10(mag))) + 1);
  const bool negative_tick = lo <= -step * (1 - 1e-9);
  return digits + (decimals > 0 ? decimals + 1 : 0) + (negative_tick ? 1 : 0);
}

PanelMargins panel_margins(const PlotSpec& spec, const std::vector<AxisRange>& ranges) {
  PanelMargins m;
  int widest = 1;
  for (const AxisRange& r : ranges) widest = std::max(widest, tick_label_chars(r.lo, r.hi));
  // The tick labels, a gap, the y label (one character tall), a gap.
  m.y_label_disp = 1.0 + kDigitWidth * widest + 0.9;
  m.left = m.y_label_disp + 1.2;
  std::size_t longest = 0;
  for (const Panel& panel : spec.panels)
    if (panel.series.size() > 1)
      for (const Series& s : panel.series) longest = std::max(longest, s.name.size());
  m.legend_gap = 1.5;
  m.legend_sample = 4.0;
  // The box: the sample, a gap, the names (drawn at 0.9 of the character height), margins.
  m.right = longest == 0 ? 2.0
                         : m.legend_gap + m.legend_sample + 1.6 + 0.9 * kNameCharWidth * static_cast<double>(longest) + 1.5;
  return m;
}

}  // namespace bondsim::plot
