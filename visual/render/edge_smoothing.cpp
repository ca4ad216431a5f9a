#include "visual/render/edge_smoothing.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace bondsim::visual {
namespace {

constexpr int min_contrast = 16;       // levels of 255: shading gradients inside a face stay below
constexpr int relative_contrast = 8;   // or 1/8 of the brightest channel around the pixel
constexpr float subpixel_strength = 0.75f;
// Distances walked along the edge: every pixel near, longer strides further out, so
// that nearly axis-aligned edges (long steps) are still ramped.
constexpr std::array<int, 11> walk_distances = {1, 2, 3, 4, 5, 6, 7, 8, 10, 12, 16};

// The unmodified frame, read with coordinates clamped to the border.
struct Frame {
  const std::uint8_t* rgba;
  int width, height;

  const std::uint8_t* at(int x, int y) const {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return rgba + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4u;
  }
  Eigen::Array3f color(int x, int y) const {
    const std::uint8_t* p = at(x, y);
    return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
  }
};

std::uint32_t word(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

int channel_gap(const std::uint8_t* a, const std::uint8_t* b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Step 1 of edge_smoothing.h: does the 4-neighbourhood of pixel `c` (n: its
// neighbours) hold an edge?
bool on_edge(const std::uint8_t* c, const std::array<const std::uint8_t*, 4>& n) {
  const std::uint32_t cw = word(c);
  if (word(n[0]) == cw && word(n[1]) == cw && word(n[2]) == cw && word(n[3]) == cw) return false;
  int contrast = 0, brightest = std::max({c[0], c[1], c[2]});
  for (const std::uint8_t* q : n) {
    contrast = std::max(contrast, channel_gap(c, q));
    brightest = std::max({brightest, int(q[0]), int(q[1]), int(q[2])});
  }
  return contrast >= std::max(min_contrast, brightest / relative_contrast);
}

struct WalkEnd {
  float distance;
  float departure;  // the two rows' average minus the edge's value there
};

// Steps 2-6 of edge_smoothing.h for a pixel on an edge; writes its RGB to `out`.
void smooth_pixel(const Frame& f, int x, int y, std::uint8_t* out) {
  const Eigen::Array3f center = f.color(x, y);
  const std::array<Eigen::Array3f, 4> differences = {f.color(x, y + 1) - center, f.color(x, y - 1) - center,
                                                     f.color(x + 1, y) - center, f.color(x - 1, y) - center};
  std::size_t largest = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (differences[k].abs().maxCoeff() > differences[largest].abs().maxCoeff()) largest = k;
  const Eigen::Vector3f axis = differences[largest].matrix().normalized();
  const auto value = [&](int px, int py) { return f.color(px, py).matrix().dot(axis); };

  const float lc = center.matrix().dot(axis);
  const float ln = value(x, y + 1), ls = value(x, y - 1), le = value(x + 1, y), lw = value(x - 1, y);
  const float lne = value(x + 1, y + 1), lnw = value(x - 1, y + 1);
  const float lse = value(x + 1, y - 1), lsw = value(x - 1, y - 1);
  const float range = std::max({lc, ln, ls, le, lw}) - std::min({lc, ln, ls, le, lw});

  // An edge running along x changes the value along y: the second differences across
  // y and across x of the three rows / columns, the middle one counted twice.
  const float change_in_y =
      2.0f * std::fabs(ln + ls - 2.0f * lc) + std::fabs(lne + lse - 2.0f * le) + std::fabs(lnw + lsw - 2.0f * lw);
  const float change_in_x =
      2.0f * std::fabs(le + lw - 2.0f * lc) + std::fabs(lne + lnw - 2.0f * ln) + std::fabs(lse + lsw - 2.0f * ls);
  const bool along_x = change_in_y >= change_in_x;
  const int across_x = along_x ? 0 : 1, across_y = along_x ? 1 : 0;
  const float l_plus = along_x ? ln : le, l_minus = along_x ? ls : lw;
  const bool toward_plus = std::fabs(l_plus - lc) >= std::fabs(l_minus - lc);
  const int side_x = toward_plus ? across_x : -across_x, side_y = toward_plus ? across_y : -across_y;
  const float l_side = toward_plus ? l_plus : l_minus;

  const float edge_value = 0.5f * (lc + l_side);
  const float end_threshold = 0.25f * std::fabs(l_side - lc);
  const auto walk = [&](int step_x, int step_y) {
    WalkEnd end{0.0f, 0.0f};
    for (const int d : walk_distances) {
      const int px = x + d * step_x, py = y + d * step_y;
      end = {static_cast<float>(d), 0.5f * (value(px, py) + value(px + side_x, py + side_y)) - edge_value};
      if (std::fabs(end.departure) >= end_threshold) break;
    }
    return end;
  };
  const WalkEnd minus = walk(-across_y, -across_x), plus = walk(across_y, across_x);
  // At the nearer end the edge steps either into this pixel's row (the rows' average
  // moves to the other side's value: the true edge crosses this pixel, blend) or into
  // the other row (the average moves to ours: the neighbour is the one to blend).
  const WalkEnd& nearer = minus.distance <= plus.distance ? minus : plus;
  const bool crossed = (nearer.departure < 0.0f) != (lc - edge_value < 0.0f);
  const float edge_blend = crossed ? 0.5f - nearer.distance / (minus.distance + plus.distance) : 0.0f;

  const float average = (2.0f * (ln + ls + le + lw) + (lne + lnw + lse + lsw)) / 12.0f;
  float offness = std::clamp(std::fabs(average - lc) / range, 0.0f, 1.0f);
  offness = offness * offness * (3.0f - 2.0f * offness);
  const float blend = std::max(edge_blend, subpixel_strength * offness * offness);

  const Eigen::Array3f mixed = center + blend * (f.color(x + side_x, y + side_y) - center);
  for (Eigen::Index k = 0; k < 3; ++k)
    out[k] = static_cast<std::uint8_t>(std::clamp(std::lround(mixed[k]), 0L, 255L));
}

}  // namespace

void EdgeSmoother::apply(Image& image) {
  source_.assign(image.rgba.begin(), image.rgba.end());
  const Frame frame{source_.data(), image.width, image.height};
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4u;
  gaps_.resize(stride);
  for (int y = 0; y < image.height; ++y) {
    const bool inner_row = y > 0 && y + 1 < image.height;
    const std::uint8_t* row = source_.data() + static_cast<std::size_t>(y) * stride;
    if (inner_row) {
      // Most pixels (background, shaded faces) differ from no 4-neighbour by as much
      // as the threshold's floor: find them with a loop over bytes that the compiler
      // vectorises, then test the rest in full.  (Alpha is 255 everywhere: gap 0.)
      // (__restrict: the byte stores could otherwise alias the rows, which stops
      // the vectorisation.)
      const std::uint8_t* __restrict mid = row;
      const std::uint8_t* __restrict up = row - stride;
      const std::uint8_t* __restrict down = row + stride;
      std::uint8_t* __restrict out = gaps_.data();
      const auto gap = [](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::max(a, b) - std::min(a, b));
      };
      for (std::size_t i = 4; i + 4 < stride; ++i)
        out[i] = std::max(std::max(gap(mid[i], up[i]), gap(mid[i], down[i])),
                          std::max(gap(mid[i], mid[i - 4]), gap(mid[i], mid[i + 4])));
    }
    for (int x = 0; x < image.width; ++x) {
      // Four pixels at a time: every byte gap below 16 = no high nibble set.
      static_assert(min_contrast == 16);
      while (inner_row && x > 0 && x + 4 < image.width) {
        std::uint64_t g[2];
        std::memcpy(g, gaps_.data() + static_cast<std::size_t>(x) * 4u, sizeof g);
        if (((g[0] | g[1]) & 0xF0F0F0F0F0F0F0F0u) != 0) break;
        x += 4;
      }
      const std::uint8_t* c = row + static_cast<std::size_t>(x) * 4u;
      bool edge;
      if (inner_row && x > 0 && x + 1 < image.width) {
        const std::uint8_t* g = gaps_.data() + static_cast<std::size_t>(x) * 4u;
        edge = std::max({g[0], g[1], g[2]}) >= min_contrast && on_edge(c, {c + stride, c - stride, c + 4, c - 4});
      } else {  // the border clamps
        edge = on_edge(c, {frame.at(x, y + 1), frame.at(x, y - 1), frame.at(x + 1, y), frame.at(x - 1, y)});
      }
      if (edge) smooth_pixel(frame, x, y, image.rgba.data() + image.offset(x, y));
    }
  }
}

}  // namespace bondsim::visual
