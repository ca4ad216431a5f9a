#pragma once
// The image and camera options that every rendering subcommand shares (`render` and
// `serve`): size, camera, background, grid, anti-aliasing, culling, lighting, PNG level,
// encoder and llvmpipe threads (docs/rendering.md lists them).

#include <CLI/CLI.hpp>
#include <string>

#include "visual/image/frame_writer.h"
#include "visual/render/camera.h"
#include "visual/render/render_options.h"

namespace bondsim::visual::cli {

struct ViewOptions {
  std::string size = "640x480";
  double azimuth = 0.0;
  double elevation = 0.0;
  double distance = 0.0;  // 0: fit the scene
  std::string target;
  double fov = 30.0;
  std::string background;
  bool grid = false;
  std::string aa;   // none | fxaa | msaa; empty: RenderOptions' default
  int samples = 0;  // 0: not given (RenderOptions' default count); implies msaa
  bool no_aa = false;
  bool no_cull = false;
  bool per_pixel = false;
  int png_level = 1;
  int encoder_threads = FrameWriterOptions{}.threads;
  int gl_threads = -1;  // -1: llvmpipe's default
};

// The options a caller may want to constrain further (CLI11 needs/excludes).
struct ViewOptionHandles {
  CLI::Option* encoder_threads = nullptr;
};

ViewOptionHandles add_view_options(CLI::App& sub, ViewOptions& o);

// The --aa name of a mode: none, fxaa, msaa.
const char* aa_name(AntiAliasing aa);

// Throw std::runtime_error naming the option for a bad value.
RenderOptions render_options_from(const ViewOptions& o);
CameraOptions camera_options_from(const ViewOptions& o);
FrameWriterOptions writer_options_from(const ViewOptions& o);
// llvmpipe reads LP_NUM_THREADS when the first context is made: call before that.
void apply_gl_threads(const ViewOptions& o);

}  // namespace bondsim::visual::cli
