#pragma once
// Compiling and linking GLSL programs; a compile or link failure is a GlError that
// carries the driver's log, since it can only be a bug in the shader source.

#include <string_view>

#include "visual/render/gl_handles.h"

namespace bondsim::visual {

GlProgram link_program(std::string_view vertex_source, std::string_view fragment_source);

// Throws GlError naming `where` and the error code if glGetError() reports one.
void check_gl(const char* where);

}  // namespace bondsim::visual
