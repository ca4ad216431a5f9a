#pragma once
// An 8-bit RGBA raster, top row first: what the renderer returns and what the PNG
// encoder and the frame writer consume.  A plain value type so that a frame can be
// moved to an encoder thread while the renderer fills the next one.

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace bondsim::visual {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row after row from the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(byte_count(w, h)) {}

  static std::size_t byte_count(int w, int h) {
    if (w <= 0 || h <= 0) throw std::invalid_argument("image size must be positive");
    return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u;
  }
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) * 4u;
  }
  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::size_t o = offset(x, y);
    return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
  }
  bool operator==(const Image&) const = default;
};

}  // namespace bondsim::visual
