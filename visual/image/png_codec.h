#pragma once
// PNG encoding and decoding through libpng.
//
// The defaults are chosen for speed, not size: for the rendered scenes (large flat
// areas of background and shaded bodies) zlib level 1 without row filters was
// measured ~5x faster than libpng's defaults and gave smaller files, which is what
// keeps PNG output from limiting the frame rate (see docs/rendering.md).

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "visual/image/image.h"

namespace bondsim::visual {

enum class PngFilter { None, Sub, Up, Average, Paeth, Adaptive };

struct PngOptions {
  int compression_level = 1;         // zlib 0 (store) .. 9 (smallest)
  PngFilter filter = PngFilter::None;
  bool keep_alpha = false;           // frames are opaque: write RGB unless asked
};

struct PngError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws PngError (bad options, libpng failure) with libpng's message.
std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options = {});

// Decodes any PNG libpng reads into 8-bit RGBA (palette, grey, 16-bit are expanded).
// Throws PngError naming `what` (e.g. a file name) if the data is not a valid PNG.
Image decode_png(std::span<const std::uint8_t> bytes, const std::string& what = "PNG data");

}  // namespace bondsim::visual
