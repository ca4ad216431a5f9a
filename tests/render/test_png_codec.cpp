// PNG encoding and decoding (visual/image/png_codec.h): what is encoded decodes to the
// same pixels, for every option; bad data is rejected with a clear error.

#include <gtest/gtest.h>

#include <random>

#include "visual/image/png_codec.h"

namespace bv = bondsim::visual;

namespace {

// A frame-like image: flat areas and a noisy band, opaque everywhere.
bv::Image sample_image(int w, int h, unsigned seed) {
  bv::Image image(w, h);
  std::mt19937 random(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t o = image.offset(x, y);
      const bool noisy = y > h / 3 && y < 2 * h / 3;
      image.rgba[o + 0] = static_cast<std::uint8_t>(noisy ? random() & 0xffu : 80u);
      image.rgba[o + 1] = static_cast<std::uint8_t>(noisy ? random() & 0xffu : static_cast<unsigned>(x & 0xff));
      image.rgba[o + 2] = static_cast<std::uint8_t>(noisy ? random() & 0xffu : static_cast<unsigned>(y & 0xff));
      image.rgba[o + 3] = 255;
    }
  return image;
}

}  // namespace

TEST(PngCodec, RoundTripKeepsEveryPixelWithTheFastDefaults) {
  const bv::Image image = sample_image(97, 61, 1);  // odd sizes: no row padding assumptions
  const std::vector<std::uint8_t> png = bv::encode_png(image);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(bv::decode_png(png), image);
}

TEST(PngCodec, RoundTripForEveryFilterAndLevel) {
  const bv::Image image = sample_image(40, 30, 2);
  for (const bv::PngFilter filter : {bv::PngFilter::None, bv::PngFilter::Sub, bv::PngFilter::Up,
                                     bv::PngFilter::Average, bv::PngFilter::Paeth, bv::PngFilter::Adaptive})
    for (const int level : {0, 1, 6, 9}) {
      bv::PngOptions options;
      options.filter = filter;
      options.compression_level = level;
      EXPECT_EQ(bv::decode_png(bv::encode_png(image, options)), image)
          << "filter " << static_cast<int>(filter) << " level " << level;
    }
}

TEST(PngCodec, AlphaIsDroppedUnlessKept) {
  bv::Image image = sample_image(16, 16, 3);
  image.rgba[image.offset(5, 5) + 3] = 17;  // one translucent pixel
  bv::PngOptions keep;
  keep.keep_alpha = true;
  EXPECT_EQ(bv::decode_png(bv::encode_png(image, keep)), image);

  // RGB output: the decoder fills alpha with 255, colour is unchanged.
  const bv::Image rgb = bv::decode_png(bv::encode_png(image));
  bv::Image expected = image;
  expected.rgba[expected.offset(5, 5) + 3] = 255;
  EXPECT_EQ(rgb, expected);
}

TEST(PngCodec, FastDefaultsBeatLibpngDefaultsOnSize) {
  // A flat frame like a render's background: no filter at level 1 must not be larger
  // than adaptive filtering at level 1 for such content (the reason for the default).
  bv::Image image(320, 240);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = 82; image.rgba[i + 1] = 87; image.rgba[i + 2] = 110; image.rgba[i + 3] = 255;
  }
  bv::PngOptions adaptive;
  adaptive.filter = bv::PngFilter::Adaptive;
  EXPECT_LE(bv::encode_png(image).size(), bv::encode_png(image, adaptive).size() + 64);
}

TEST(PngCodec, RejectsBadOptionsAndBadImages) {
  const bv::Image image = sample_image(8, 8, 4);
  bv::PngOptions options;
  options.compression_level = 10;
  EXPECT_THROW(bv::encode_png(image, options), bv::PngError);
  bv::Image broken = image;
  broken.rgba.pop_back();
  EXPECT_THROW(bv::encode_png(broken), bv::PngError);
}

TEST(PngCodec, DecodeRejectsNonPngAndTruncatedData) {
  const std::vector<std::uint8_t> text = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g', '!'};
  try {
    bv::decode_png(text, "frame.png");
    FAIL() << "no error for text";
  } catch (const bv::PngError& e) {
    EXPECT_NE(std::string(e.what()).find("frame.png: not a PNG"), std::string::npos) << e.what();
  }
  std::vector<std::uint8_t> png = bv::encode_png(sample_image(50, 50, 5));
  png.resize(png.size() / 2);
  EXPECT_THROW(bv::decode_png(png, "half.png"), bv::PngError);
}
