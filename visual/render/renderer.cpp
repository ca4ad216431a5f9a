#include "visual/render/renderer.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "visual/render/allocator_tuning.h"
#include "visual/render/body_shaders.h"
#include "visual/render/edge_smoothing.h"
#include "visual/render/gl_handles.h"
#include "visual/render/osmesa_context.h"
#include "visual/render/shader_program.h"

namespace bondsim::visual {
namespace {

struct Vertex {
  float position[3];
  float normal[3];
};

// One draw call per rendered body: its meshes are contiguous in the index buffer.
struct BodyDraw {
  std::size_t body = 0;
  std::size_t first_index = 0;
  GLsizei index_count = 0;
  Eigen::Vector3f color;
};

void check_options(const RenderOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
    throw std::invalid_argument("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                ", expected 1..16384 on each side");
  if (o.anti_aliasing == AntiAliasing::Multisample && o.samples < 1)
    throw std::invalid_argument("anti-aliasing samples must be >= 1 (1 = off)");
}

GlRenderbuffer make_storage(GLenum format, int samples, int width, int height) {
  GlRenderbuffer buffer = make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, buffer.get());
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return buffer;
}

}  // namespace

struct Renderer::State {
  RenderOptions options;
  OsMesaContext context;  // first: destroyed last, after every GL object below
  GlProgram program;
  GLint model_view_location = -1, projection_location = -1, color_location = -1, lit_location = -1;
  GlBuffer vertices, indices, grid_vertices;
  GlVertexArray body_array, grid_array;
  GLsizei grid_vertex_count = 0;
  std::vector<BodyDraw> draws;
  std::size_t body_count = 0;
  std::size_t triangles = 0;
  // Drawing goes to `draw_fbo` (multisampled with AntiAliasing::Multisample); the image
  // is read from `read_fbo`, which is `draw_fbo` itself without multisampling.
  GlRenderbuffer draw_color, draw_depth, resolve_color;
  GlFramebuffer draw_fbo, resolve_fbo;
  // With AntiAliasing::PostProcess, run on the frame once it is read back.
  std::unique_ptr<EdgeSmoother> smoother;

  explicit State(RenderOptions o) : options(std::move(o)) {}
  GLuint read_fbo() const { return resolve_fbo ? resolve_fbo.get() : draw_fbo.get(); }
};

namespace {

void upload_meshes(Renderer::State& s, const Scene& scene);
void make_framebuffers(Renderer::State& s);
void upload_grid(Renderer::State& s, const FloorGrid& grid);

}  // namespace

Renderer::Renderer(const Scene& scene, RenderOptions options) {
  check_options(options);
  if (options.keep_freed_memory) keep_freed_memory_in_process();
  state_ = std::make_unique<State>(std::move(options));
  State& s = *state_;
  s.body_count = scene.bodies.size();

  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (multisample_count(s.options) > max_samples)
    throw std::invalid_argument("anti-aliasing with " + std::to_string(s.options.samples) +
                                " samples, expected 1.." + std::to_string(max_samples) + " on " +
                                s.context.renderer());

  s.program = s.options.lighting == Lighting::PerPixel
                  ? link_program(shaders::phong_vertex, shaders::phong_fragment)
                  : link_program(shaders::gouraud_vertex, shaders::gouraud_fragment);
  s.model_view_location = glGetUniformLocation(s.program.get(), "model_view");
  s.projection_location = glGetUniformLocation(s.program.get(), "projection");
  s.color_location = glGetUniformLocation(s.program.get(), "color");
  s.lit_location = glGetUniformLocation(s.program.get(), "lit");

  upload_meshes(s, scene);
  if (s.options.show_floor_grid) upload_grid(s, s.options.floor_grid);
  make_framebuffers(s);
  if (s.options.anti_aliasing == AntiAliasing::PostProcess) s.smoother = std::make_unique<EdgeSmoother>();

  // The projection flips y (render_into), so GL's bottom row holds the
  // image's top row and glReadPixels yields rows top first with no copy; the flip
  // mirrors the winding, hence clockwise front faces.
  glFrontFace(GL_CW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (s.options.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  }
  if (multisample_count(s.options) > 1) glEnable(GL_MULTISAMPLE);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  check_gl("renderer set-up");
}

Renderer::~Renderer() {
  if (state_) state_->context.make_current();
}

namespace {

void upload_meshes(Renderer::State& s, const Scene& scene) {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const Body& body = scene.bodies[b];
    if (!body.rendered) continue;
    BodyDraw draw;
    draw.body = b;
    draw.first_index = indices.size();
    draw.color = body.color.cwiseMax(0.0f).cwiseMin(1.0f);
    for (const Mesh& mesh : body.meshes) {
      if (mesh.normals.size() != mesh.positions.size())
        throw std::invalid_argument("body " + body.name + ": a mesh has " +
                                    std::to_string(mesh.normals.size()) + " normals for " +
                                    std::to_string(mesh.positions.size()) + " positions");
      const auto base = static_cast<std::uint32_t>(vertices.size());
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Eigen::Vector3f& p = mesh.positions[i];
        const Eigen::Vector3f& n = mesh.normals[i];
        vertices.push_back(Vertex{{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}});
      }
      for (const std::uint32_t index : mesh.indices) {
        if (index >= mesh.positions.size())
          throw std::invalid_argument("body " + body.name + ": mesh index " + std::to_string(index) +
                                      " beyond its " + std::to_string(mesh.positions.size()) + " vertices");
        indices.push_back(base + index);
      }
    }
    draw.index_count = static_cast<GLsizei>(indices.size() - draw.first_index);
    s.triangles += static_cast<std::size_t>(draw.index_count) / 3;
    if (draw.index_count > 0) s.draws.push_back(draw);
  }

  s.body_array = make_vertex_array();
  glBindVertexArray(s.body_array.get());
  s.vertices = make_buffer();
  glBindBuffer(GL_ARRAY_BUFFER, s.vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STATIC_DRAW);
  s.indices = make_buffer();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glBindVertexArray(0);
  check_gl("mesh upload");
}

void upload_grid(Renderer::State& s, const FloorGrid& grid) {
  const std::vector<Eigen::Vector3f> lines = floor_grid_lines(grid);
  std::vector<float> flat;
  flat.reserve(lines.size() * 3);
  for (const Eigen::Vector3f& p : lines) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  s.grid_array = make_vertex_array();
  glBindVertexArray(s.grid_array.get());
  s.grid_vertices = make_buffer();
  glBindBuffer(GL_ARRAY_BUFFER, s.grid_vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(flat.size() * sizeof(float)), flat.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  s.grid_vertex_count = static_cast<GLsizei>(lines.size());
  check_gl("floor grid upload");
}

void make_framebuffers(Renderer::State& s) {
  const int w = s.options.width, h = s.options.height, samples = multisample_count(s.options);
  s.draw_color = make_storage(GL_RGBA8, samples, w, h);
  s.draw_depth = make_storage(GL_DEPTH_COMPONENT24, samples, w, h);
  s.draw_fbo = make_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, s.draw_fbo.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.draw_color.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.draw_depth.get());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the drawing framebuffer is incomplete");
  if (samples > 1) {
    s.resolve_color = make_storage(GL_RGBA8, 1, w, h);
    s.resolve_fbo = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, s.resolve_fbo.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.resolve_color.get());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the anti-aliasing resolve framebuffer is incomplete");
  }
  check_gl("framebuffer set-up");
}

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

Image Renderer::render(std::span<const Eigen::Isometry3d> body_poses, const Camera& camera) {
  Image image;
  render_into(body_poses, camera, image);
  return image;
}

void Renderer::render_into(std::span<const Eigen::Isometry3d> body_poses, const Camera& camera,
                           Image& image) {
  State& s = *state_;
  if (body_poses.size() != s.body_count)
    throw std::invalid_argument("render: " + std::to_string(body_poses.size()) + " body poses given, expected " +
                                std::to_string(s.body_count));
  s.context.make_current();
  const int w = s.options.width, h = s.options.height;
  if (image.width != w || image.height != h || image.rgba.size() != Image::byte_count(w, h)) image = Image(w, h);

  glBindFramebuffer(GL_FRAMEBUFFER, s.draw_fbo.get());
  glViewport(0, 0, w, h);
  const Eigen::Vector3f& bg = s.options.background;
  glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  Eigen::Matrix4d projection = camera.projection_matrix(static_cast<double>(w) / h);
  projection.row(1) *= -1.0;  // rows top first in memory: see the constructor
  const Eigen::Matrix4d view = camera.view_matrix();

  glUseProgram(s.program.get());
  const Eigen::Matrix4f projection_f = to_float(projection);
  glUniformMatrix4fv(s.projection_location, 1, GL_FALSE, projection_f.data());
  glUniform1i(s.lit_location, 1);
  glBindVertexArray(s.body_array.get());
  for (const BodyDraw& draw : s.draws) {
    const Eigen::Matrix4f model_view = to_float(view * body_poses[draw.body].matrix());
    glUniformMatrix4fv(s.model_view_location, 1, GL_FALSE, model_view.data());
    glUniform3fv(s.color_location, 1, draw.color.data());
    glDrawElements(GL_TRIANGLES, draw.index_count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(draw.first_index * sizeof(std::uint32_t)));
  }
  if (s.grid_vertex_count > 0) {
    const Eigen::Matrix4f view_f = to_float(view);
    glUniformMatrix4fv(s.model_view_location, 1, GL_FALSE, view_f.data());
    glUniform3fv(s.color_location, 1, s.options.floor_grid.color.data());
    glUniform1i(s.lit_location, 0);
    glBindVertexArray(s.grid_array.get());
    glDrawArrays(GL_LINES, 0, s.grid_vertex_count);
  }
  glBindVertexArray(0);

  if (s.resolve_fbo) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.draw_fbo.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolve_fbo.get());
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.read_fbo());
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  check_gl("render");
  // The smoother treats x and y alike, so the flipped row order does not matter to it.
  if (s.smoother) s.smoother->apply(image);
}

const RenderOptions& Renderer::options() const { return state_->options; }
std::size_t Renderer::triangle_count() const { return state_->triangles; }
std::string Renderer::gl_renderer() const { return state_->context.renderer(); }

}  // namespace bondsim::visual
