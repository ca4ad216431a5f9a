#pragma once
// Pixel checks on a decoded plot of bondsim/plot/png_plot: where a panel's frame is,
// and whether a curve of a given colour is drawn where its data say, and only there.
// What a plot promises: the x data span the frame from left to right, the y data span
// it from bottom to top with a 5% margin on each side, the first curve of a panel is
// drawn in (31, 119, 180), the background is white.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "visual/image/png_codec.h"

namespace bondsim::test {

using visual::Image;
using Rgb = std::array<int, 3>;

constexpr Rgb kFirstCurve = {31, 119, 180};

inline Image read_png_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return visual::decode_png(bytes, p.string());
}

// The black frame and text (antialiased to ~68 grey), not the light grid (>= 187).
inline bool is_dark(const Image& im, int x, int y) {
  const auto p = im.pixel(x, y);
  return p[0] < 150 && p[1] < 150 && p[2] < 150;
}

inline bool is_white(const Image& im, int x, int y) {
  const auto p = im.pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// The core of a curve of colour c: its edges blend towards the background, so a pixel
// counts when its channels differ from c by less than 60 in all.
inline bool is_colour(const Image& im, int x, int y, const Rgb& c) {
  const auto p = im.pixel(x, y);
  return std::abs(p[0] - c[0]) + std::abs(p[1] - c[1]) + std::abs(p[2] - c[2]) < 60;
}

// Pixel rows and columns of a panel's box lines; found() is false without a frame.
struct PlotFrame {
  int left = -1, right = -1, top = -1, bottom = -1;
  bool found() const { return left >= 0 && right > left && top >= 0 && bottom > top; }
};

// The frame of the panel in rows [row0, row1): the outermost rows and columns in which
// dark pixels run across more than half of the panel (tick labels and ticks are short).
inline PlotFrame find_frame(const Image& im, int row0, int row1) {
  PlotFrame f;
  for (int y = row0; y < row1; ++y) {
    int n = 0;
    for (int x = 0; x < im.width; ++x) n += is_dark(im, x, y);
    if (2 * n > im.width) {
      if (f.top < 0) f.top = y;
      f.bottom = y;
    }
  }
  if (f.top < 0) return f;
  for (int x = 0; x < im.width; ++x) {
    int n = 0;
    for (int y = f.top; y <= f.bottom; ++y) n += is_dark(im, x, y);
    if (2 * n > f.bottom - f.top + 1) {
      if (f.left < 0) f.left = x;
      f.right = x;
    }
  }
  return f;
}

// The data window of a panel: x over its range, y over its range and 5% on each side.
struct DataWindow {
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
};

inline DataWindow window_of(const std::vector<double>& x, const std::vector<double>& y) {
  DataWindow w;
  w.x_lo = *std::min_element(x.begin(), x.end());
  w.x_hi = *std::max_element(x.begin(), x.end());
  const double lo = *std::min_element(y.begin(), y.end()), hi = *std::max_element(y.begin(), y.end());
  w.y_lo = lo - 0.05 * (hi - lo);
  w.y_hi = hi + 0.05 * (hi - lo);
  return w;
}

struct CurveCheck {
  std::size_t pixels = 0;       // pixels of the curve's colour inside the frame
  double farthest_sample = 0;   // px from a data sample to the nearest pixel of the colour
  double farthest_pixel = 0;    // px from a pixel of the colour to the data's polyline
};

// Compares the pixels of colour c inside frame f with the polyline through (x[i], y[i])
// mapped into the frame by window w.
inline CurveCheck check_curve(const Image& im, const PlotFrame& f, const DataWindow& w,
                              const std::vector<double>& x, const std::vector<double>& y, const Rgb& c) {
  auto px = [&](double v) { return f.left + (v - w.x_lo) / (w.x_hi - w.x_lo) * (f.right - f.left); };
  auto py = [&](double v) { return f.bottom - (v - w.y_lo) / (w.y_hi - w.y_lo) * (f.bottom - f.top); };
  std::vector<std::array<double, 2>> curve;
  std::vector<std::array<int, 2>> pixels;
  for (std::size_t i = 0; i < x.size(); ++i) curve.push_back({px(x[i]), py(y[i])});
  for (int yy = f.top; yy <= f.bottom; ++yy)
    for (int xx = f.left; xx <= f.right; ++xx)
      if (is_colour(im, xx, yy, c)) pixels.push_back({xx, yy});
  CurveCheck r;
  r.pixels = pixels.size();
  for (const auto& s : curve) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : pixels) nearest = std::min(nearest, std::hypot(p[0] - s[0], p[1] - s[1]));
    r.farthest_sample = std::max(r.farthest_sample, nearest);
  }
  for (const auto& p : pixels) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const auto& a = curve[i];
      const auto& b = curve[i + 1];
      const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
      const double u = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, std::hypot(p[0] - (a[0] + u * dx), p[1] - (a[1] + u * dy)));
    }
    r.farthest_pixel = std::max(r.farthest_pixel, nearest);
  }
  return r;
}

// Fraction of the image's pixels that are white background.
inline double white_fraction(const Image& im) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += is_white(im, x, y);
  return static_cast<double>(n) / (static_cast<double>(im.width) * im.height);
}

}  // namespace bondsim::test
