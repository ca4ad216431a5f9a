#pragma once
// Move-only owners of OpenGL object names, so that a Renderer that fails half-way
// through its set-up releases what it made.  They must be destroyed with their
// context current (the Renderer makes it current in its destructor).

#include <utility>

#include "visual/render/gl.h"

namespace bondsim::visual {

template <void (*Delete)(GLuint)>
class GlName {
 public:
  GlName() = default;
  explicit GlName(GLuint name) : name_(name) {}
  ~GlName() { if (name_) Delete(name_); }
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      if (name_) Delete(name_);
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }

 private:
  GLuint name_ = 0;
};

inline void delete_buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void delete_vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void delete_framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void delete_renderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
inline void delete_program(GLuint n) { glDeleteProgram(n); }
inline void delete_shader(GLuint n) { glDeleteShader(n); }

using GlBuffer = GlName<delete_buffer>;
using GlVertexArray = GlName<delete_vertex_array>;
using GlFramebuffer = GlName<delete_framebuffer>;
using GlRenderbuffer = GlName<delete_renderbuffer>;
using GlProgram = GlName<delete_program>;
using GlShader = GlName<delete_shader>;

inline GlBuffer make_buffer() { GLuint n = 0; glGenBuffers(1, &n); return GlBuffer(n); }
inline GlVertexArray make_vertex_array() { GLuint n = 0; glGenVertexArrays(1, &n); return GlVertexArray(n); }
inline GlFramebuffer make_framebuffer() { GLuint n = 0; glGenFramebuffers(1, &n); return GlFramebuffer(n); }
inline GlRenderbuffer make_renderbuffer() { GLuint n = 0; glGenRenderbuffers(1, &n); return GlRenderbuffer(n); }

}  // namespace bondsim::visual
