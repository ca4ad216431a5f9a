#pragma once
// The off-screen renderer: a Scene's meshes are uploaded once into GPU buffers; each
// frame only the bodies' model matrices and the camera change.  One Renderer owns one
// OSMesa context and must be used by one thread at a time (it makes its context
// current on the calling thread in render()).
//
// Output is deterministic: the same scene, options, poses and camera give the same
// bytes, in any order of frames and in any process (llvmpipe's rasteriser is exact
// given its inputs, and all matrices are computed in double here then rounded).

#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>

#include "visual/image/image.h"
#include "visual/render/camera.h"
#include "visual/render/render_options.h"
#include "visual/scene/scene.h"

namespace bondsim::visual {

class Renderer {
 public:
  // Throws GlError (no context, GL failure), std::invalid_argument (bad options).
  Renderer(const Scene& scene, RenderOptions options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // body_poses[k] is body k's frame in the viewer frame; one per scene body.
  Image render(std::span<const Eigen::Isometry3d> body_poses, const Camera& camera);
  // The same, into `image` (resized if needed), so a caller can reuse a buffer.
  void render_into(std::span<const Eigen::Isometry3d> body_poses, const Camera& camera, Image& image);

  const RenderOptions& options() const;
  std::size_t triangle_count() const;  // uploaded, over all rendered bodies
  std::string gl_renderer() const;     // GL_RENDERER, e.g. "llvmpipe (...)"

 struct State;  // opaque: GL objects and upload tables, defined in renderer.cpp

 private:
  std::unique_ptr<State> state_;
};

}  // namespace bondsim::visual
