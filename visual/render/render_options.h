#pragma once
// What a Renderer is set up with: fixed for its lifetime (image size, anti-aliasing,
// background, culling, floor grid).  The camera and the poses change per frame.

#include <Eigen/Core>

#include "visual/render/floor_grid.h"

namespace bondsim::visual {

// Where lighting is computed (body_shaders.h): per vertex is the faster default.
enum class Lighting { PerVertex, PerPixel };

// How edges are anti-aliased.  PostProcess (`--aa fxaa`) draws the frame once per pixel
// and then blends pixels along high-contrast edges (edge_smoothing.h); Multisample
// (`--aa msaa`) rasterises and shades `samples` samples per pixel, which on llvmpipe
// costs several times a frame without anti-aliasing (docs/rendering.md has numbers).
enum class AntiAliasing { None, PostProcess, Multisample };

struct RenderOptions {
  int width = 640;
  int height = 480;
  AntiAliasing anti_aliasing = AntiAliasing::PostProcess;
  // Samples per pixel with AntiAliasing::Multisample (1 = no multisampling; llvmpipe
  // offers up to 4); ignored otherwise.
  int samples = 4;
  Eigen::Vector3f background{0.32f, 0.34f, 0.43f};
  // Skips triangles facing away (meshes are counter-clockwise outside); measured to
  // about double the frame rate on llvmpipe.  Turn off for meshes with bad winding.
  bool cull_back_faces = true;
  // (A flag beside a value rather than std::optional: GCC 12 reports false
  // maybe-uninitialized warnings when copying an empty optional of it under ASan.)
  bool show_floor_grid = false;
  FloorGrid floor_grid;
  Lighting lighting = Lighting::PerVertex;
  // See allocator_tuning.h.
  bool keep_freed_memory = true;
};

// Samples per pixel the drawing framebuffer gets: 1 unless multisampling.
inline int multisample_count(const RenderOptions& o) {
  return o.anti_aliasing == AntiAliasing::Multisample ? o.samples : 1;
}

}  // namespace bondsim::visual
