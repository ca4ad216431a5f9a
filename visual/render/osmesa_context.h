#pragma once
// An off-screen OpenGL 4.5 core-profile context from OSMesa (llvmpipe).  All drawing
// goes into framebuffer objects (see renderer.cpp), so the window-system buffer that
// OSMesa insists on is a single pixel: the frame never takes OSMesa's extra copy.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

struct osmesa_context;  // OSMesaContext, without pulling GL/gl.h into every includer

namespace bondsim::visual {

struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OsMesaContext {
 public:
  OsMesaContext();   // throws GlError if OSMesa cannot give a 4.5 core context
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes the context current on the calling thread (cheap if it already is).
  void make_current();

  std::string renderer() const;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version() const;

 private:
  osmesa_context* context_ = nullptr;
  std::array<std::uint8_t, 4> pixel_{};  // the 1x1 default framebuffer
};

}  // namespace bondsim::visual
