#include "visual/cli/view_options.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "visual/cli/scene_options.h"

namespace bondsim::visual::cli {

namespace {

void parse_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  std::size_t used_w = 0, used_h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    width = std::stoi(text.substr(0, x), &used_w);
    height = std::stoi(text.substr(x + 1), &used_h);
  } catch (const std::exception&) {
    used_w = 0;
  }
  if (x == std::string::npos || used_w != x || used_h != text.size() - x - 1 || width < 1 || height < 1 ||
      width > 16384 || height > 16384)
    throw std::runtime_error("--size: '" + text + "', expected WIDTHxHEIGHT such as 640x480 (1..16384 each)");
}

Eigen::Vector3d parse_vector3(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_value_list(text, option);
  if (v.size() != 3)
    throw std::runtime_error(option + ": " + std::to_string(v.size()) + " values, expected 3 (x,y,z)");
  return {v[0], v[1], v[2]};
}

}  // namespace

const char* aa_name(AntiAliasing aa) {
  switch (aa) {
    case AntiAliasing::None: return "none";
    case AntiAliasing::PostProcess: return "fxaa";
    case AntiAliasing::Multisample: return "msaa";
  }
  return "?";
}

ViewOptionHandles add_view_options(CLI::App& sub, ViewOptions& o) {
  ViewOptionHandles h;
  sub.add_option("--size", o.size, "image size (default 640x480)")->type_name("WxH");
  sub.add_option("--azimuth", o.azimuth, "camera azimuth about the viewer's y axis, degrees (default 0)");
  sub.add_option("--elevation", o.elevation, "camera elevation above the target, degrees (default 0)");
  sub.add_option("--distance", o.distance, "camera distance from the target, mm (default: fit the scene)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--target", o.target, "point looked at, viewer frame, mm (default: the scene's centre)")
      ->type_name("X,Y,Z");
  sub.add_option("--fov", o.fov, "vertical field of view, degrees (default 30)")->check(CLI::Range(1.0, 179.0));
  sub.add_option("--background", o.background, "background colour, each 0..1 (default 0.32,0.34,0.43)")
      ->type_name("R,G,B");
  sub.add_flag("--grid", o.grid, "draw a floor grid just below the scene");
  CLI::Option* aa = sub.add_option("--aa", o.aa,
                                   "anti-aliasing: none, fxaa (post-process edge blending, fast) or msaa "
                                   "(multisampling) (default " +
                                       std::string(aa_name(RenderOptions{}.anti_aliasing)) + ")")
                        ->check(CLI::IsMember({"none", "fxaa", "msaa"}));
  CLI::Option* samples =
      sub.add_option("--samples", o.samples, "multisampling samples per pixel, implies --aa msaa (default 4; 1 = off)")
          ->check(CLI::Range(1, 64));
  sub.add_flag("--no-aa", o.no_aa, "turn anti-aliasing off (same as --aa none)")->excludes(samples)->excludes(aa);
  sub.add_flag("--no-cull", o.no_cull, "draw back faces too (for meshes with inconsistent winding)");
  sub.add_flag("--per-pixel-lighting", o.per_pixel, "light per pixel (Phong) instead of per vertex: slower");
  sub.add_option("--png-level", o.png_level, "zlib level 0..9 (default 1: fast)")->check(CLI::Range(0, 9));
  h.encoder_threads = sub.add_option("--encoder-threads", o.encoder_threads,
                                     "PNG encoder threads for --frames (default 2)")
                          ->check(CLI::Range(1, 64));
  sub.add_option("--gl-threads", o.gl_threads,
                 "llvmpipe rasteriser threads (sets LP_NUM_THREADS; default: llvmpipe's, one per core)")
      ->check(CLI::Range(0, 64));
  return h;
}

RenderOptions render_options_from(const ViewOptions& o) {
  RenderOptions r;
  parse_size(o.size, r.width, r.height);
  if (o.no_aa) {
    r.anti_aliasing = AntiAliasing::None;
  } else if (!o.aa.empty()) {
    r.anti_aliasing = o.aa == "none" ? AntiAliasing::None
                      : o.aa == "fxaa" ? AntiAliasing::PostProcess
                      : o.aa == "msaa" ? AntiAliasing::Multisample
                                       : throw std::runtime_error("--aa: '" + o.aa + "', expected none, fxaa or msaa");
    if (o.samples > 0 && r.anti_aliasing != AntiAliasing::Multisample)
      throw std::runtime_error("--samples: given with --aa " + o.aa + ", expected --aa msaa (or no --aa)");
  } else if (o.samples > 0) {
    r.anti_aliasing = AntiAliasing::Multisample;
  }
  if (o.samples > 0) r.samples = o.samples;
  r.cull_back_faces = !o.no_cull;
  r.lighting = o.per_pixel ? Lighting::PerPixel : Lighting::PerVertex;
  r.show_floor_grid = o.grid;
  if (!o.background.empty()) {
    const Eigen::Vector3d c = parse_vector3(o.background, "--background");
    if ((c.array() < 0.0).any() || (c.array() > 1.0).any())
      throw std::runtime_error("--background: '" + o.background + "', expected r,g,b each in 0..1");
    r.background = c.cast<float>();
  }
  return r;
}

CameraOptions camera_options_from(const ViewOptions& o) {
  CameraOptions c;
  c.azimuth_deg = o.azimuth;
  c.elevation_deg = o.elevation;
  if (o.distance > 0.0) c.distance_mm = o.distance;
  if (!o.target.empty()) c.target_mm = parse_vector3(o.target, "--target");
  c.fov_y_deg = o.fov;
  return c;
}

FrameWriterOptions writer_options_from(const ViewOptions& o) {
  FrameWriterOptions w;
  w.threads = o.encoder_threads;
  w.png.compression_level = o.png_level;
  return w;
}

void apply_gl_threads(const ViewOptions& o) {
  if (o.gl_threads >= 0) ::setenv("LP_NUM_THREADS", std::to_string(o.gl_threads).c_str(), 1);
}

}  // namespace bondsim::visual::cli
