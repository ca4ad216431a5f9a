#include "visual/render/shader_program.h"

#include <cstdio>
#include <string>
#include <vector>

#include "visual/render/osmesa_context.h"

namespace bondsim::visual {
namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1));
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1));
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

GlShader compile(GLenum type, std::string_view source, const char* kind) {
  GlShader shader(glCreateShader(type));
  const char* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader.get(), 1, &text, &length);
  glCompileShader(shader.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE)
    throw GlError(std::string(kind) + " shader does not compile: " + shader_log(shader.get()));
  return shader;
}

}  // namespace

GlProgram link_program(std::string_view vertex_source, std::string_view fragment_source) {
  const GlShader vertex = compile(GL_VERTEX_SHADER, vertex_source, "vertex");
  const GlShader fragment = compile(GL_FRAGMENT_SHADER, fragment_source, "fragment");
  GlProgram program(glCreateProgram());
  glAttachShader(program.get(), vertex.get());
  glAttachShader(program.get(), fragment.get());
  glLinkProgram(program.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) throw GlError("shader program does not link: " + program_log(program.get()));
  glDetachShader(program.get(), vertex.get());
  glDetachShader(program.get(), fragment.get());
  return program;
}

void check_gl(const char* where) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw GlError(std::string("OpenGL error ") + code + " in " + where);
}

}  // namespace bondsim::visual
