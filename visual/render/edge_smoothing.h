#pragma once
// Post-process anti-aliasing (AntiAliasing::PostProcess, `--aa fxaa`), in the manner of
// FXAA: the frame is drawn once per pixel, read back, and pixels on high-contrast edges
// are blended with the neighbour across the edge, by how far along a step of the
// rasterised staircase they sit.
//
// It runs on the CPU, on the frame glReadPixels returned.  The same algorithm as a
// full-screen fragment-shader pass was measured first and is far slower on llvmpipe,
// which runs every branch and loop iteration of a shader for all pixels of a block:
// a pass that only fetched the 5-pixel cross cost ~2.9 ms per 640x480 frame, the full
// pass 19-47 ms, against ~10 ms for the whole 4x MSAA frame (docs/rendering.md).  Here
// a pixel whose 4 neighbours are the same colour (background, flat faces) costs a few
// compares, and only the few percent on edges pay for the rest.
//
// Per pixel:
//  1. if no channel differs from a 4-neighbour's by more than a threshold (16 levels,
//     or 1/8 of the brightest channel around), the pixel stays as it is -- the inside
//     of a shaded face and the background are never touched.  (FXAA measures luma;
//     a red body on the default grey-blue background has nearly its luma, so here the
//     largest channel difference is used);
//  2. from there on each colour counts by one number, its coordinate along that largest
//     difference (for an edge between two colours, this separates them fully); with the
//     diagonal neighbours, the edge runs along x if the value changes more in y than in
//     x (second differences over the 3x3 neighbourhood), else along y;
//  3. the neighbour across the edge is the one with the larger step;
//  4. a walk along the edge over the pair of rows (the pixel's and that neighbour's)
//     finds, on either side, where their average stops looking like this edge: the ends
//     of this step of the staircase a slanted edge rasterises to;
//  5. a pixel nearer an end where the edge steps into its own row is blended more (0 at
//     the middle of a step, up to 1/2 at its end), which turns the staircase into a
//     ramp; isolated pixels and thin features get a blend from how far the pixel sits
//     from its 3x3 average instead; the larger of the two is used;
//  6. the output is pixel + blend * (neighbour across - pixel), rounded.
// Every step reads the unmodified frame, so the result does not depend on the order
// pixels are visited, and it is a pure function of the frame (deterministic).

#include <cstdint>
#include <vector>

#include "visual/image/image.h"

namespace bondsim::visual {

class EdgeSmoother {
 public:
  // Smooths `image` in place (alpha is left alone).
  void apply(Image& image);

 private:
  // Reused across frames: the frame before smoothing; per byte of a row, the largest
  // difference from the 4 neighbours' same channel.
  std::vector<std::uint8_t> source_, gaps_;
};

}  // namespace bondsim::visual
