// PNG encoding with libpng's full API (the simplified API cannot choose the zlib level
// and filter, which is the point of the fast defaults).
//
// libpng reports errors by longjmp; the functions that call setjmp below hold only
// trivially destructible locals, so the jump never skips a C++ destructor, and the
// error text is carried out in a plain buffer and turned into an exception after it.

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <new>

#include "visual/image/png_codec.h"

namespace bondsim::visual {
namespace {

struct WriteState {
  std::vector<std::uint8_t>* out = nullptr;
  char error[256] = {};
};

extern "C" void on_png_write_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<WriteState*>(png_get_error_ptr(png));
  std::strncpy(state->error, message, sizeof state->error - 1);
  png_longjmp(png, 1);
}

extern "C" void on_png_write_warning(png_structp, png_const_charp) {}

extern "C" void on_png_write_data(png_structp png, png_bytep data, png_size_t length) {
  auto* state = static_cast<WriteState*>(png_get_io_ptr(png));
  try {
    state->out->insert(state->out->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory while writing PNG");
  }
}

extern "C" void on_png_flush(png_structp) {}

int libpng_filter(PngFilter filter) {
  switch (filter) {
    case PngFilter::None: return PNG_FILTER_NONE;
    case PngFilter::Sub: return PNG_FILTER_SUB;
    case PngFilter::Up: return PNG_FILTER_UP;
    case PngFilter::Average: return PNG_FILTER_AVG;
    case PngFilter::Paeth: return PNG_FILTER_PAETH;
    case PngFilter::Adaptive: return PNG_ALL_FILTERS;
  }
  return PNG_FILTER_NONE;
}

// Returns false on a libpng error (the message is in state.error).
bool write_png(png_structp png, png_infop info, const Image& image, const PngOptions& options,
               png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_compression_level(png, options.compression_level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, libpng_filter(options.filter));
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               options.keep_alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  // The image rows are RGBA; for an RGB file libpng drops the fourth byte itself.
  if (!options.keep_alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != Image::byte_count(image.width, image.height))
    throw PngError("cannot encode PNG: image buffer does not match its size");
  if (options.compression_level < 0 || options.compression_level > 9)
    throw PngError("PNG compression level " + std::to_string(options.compression_level) +
                   ", expected 0..9");

  std::vector<std::uint8_t> out;
  // A frame compresses to a fraction of its raw size; this avoids most regrowth.
  out.reserve(image.rgba.size() / 4);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + image.offset(0, y));

  WriteState state;
  state.out = &out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_png_write_error,
                                            on_png_write_warning);
  if (!png) throw PngError("libpng could not create a write structure");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw PngError("libpng could not create an info structure");
  }
  png_set_write_fn(png, &state, on_png_write_data, on_png_flush);
  const bool ok = write_png(png, info, image, options, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) throw PngError(std::string("PNG encoding failed: ") + state.error);
  return out;
}

}  // namespace bondsim::visual
