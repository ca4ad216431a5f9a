// PNG decoding with libpng into 8-bit RGBA.  Used to verify what the encoder wrote
// (tests) and by tools that compare frames; the same setjmp discipline as
// png_encode.cpp: no C++ object with a destructor lives across the jump.

#include <png.h>

#include <csetjmp>
#include <cstring>

#include "visual/image/png_codec.h"

namespace bondsim::visual {
namespace {

struct ReadState {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t position = 0;
  char error[256] = {};
};

extern "C" void on_png_read_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
  std::strncpy(state->error, message, sizeof state->error - 1);
  png_longjmp(png, 1);
}

extern "C" void on_png_read_warning(png_structp, png_const_charp) {}

extern "C" void on_png_read_data(png_structp png, png_bytep out, png_size_t length) {
  auto* state = static_cast<ReadState*>(png_get_io_ptr(png));
  if (state->size - state->position < length) png_error(png, "PNG data ends early");
  std::memcpy(out, state->data + state->position, length);
  state->position += length;
}

// Reads the header and sets up expansion to RGBA8; false on error.
bool read_header(png_structp png, png_infop info, png_uint_32* width, png_uint_32* height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_set_expand(png);          // palette and low-bit grey to 8 bit, tRNS to alpha
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  return png_get_rowbytes(png, info) == static_cast<png_size_t>(*width) * 4u;
}

bool read_rows(png_structp png, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

Image decode_png(std::span<const std::uint8_t> bytes, const std::string& what) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0)
    throw PngError(what + ": not a PNG (bad signature)");
  ReadState state;
  state.data = bytes.data();
  state.size = bytes.size();
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_read_error,
                                           on_png_read_warning);
  if (!png) throw PngError("libpng could not create a read structure");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw PngError("libpng could not create an info structure");
  }
  png_set_read_fn(png, &state, on_png_read_data);
  png_uint_32 width = 0, height = 0;
  if (!read_header(png, info, &width, &height) || width == 0 || height == 0 ||
      width > 1u << 16 || height > 1u << 16) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw PngError(what + ": unreadable PNG header" +
                   (state.error[0] ? std::string(": ") + state.error : std::string()));
  }
  Image image(static_cast<int>(width), static_cast<int>(height));
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y)
    rows[y] = image.rgba.data() + image.offset(0, static_cast<int>(y));
  const bool ok = read_rows(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw PngError(what + ": corrupt PNG: " + state.error);
  return image;
}

}  // namespace bondsim::visual
